// Lab 7's changes: while dragging only our image follows (every frame); WebGL and the difference
// catch up when the pointer rests for a moment or is released — SwiftShader's frame and the
// read-back would otherwise cost more than a frame — and the link is saved when the drag rests.
import type { Kit } from '../../app/page-kit.ts';
import type { schema } from './params.ts';

/** While dragging, the WebGL comparison runs once the pointer has rested this long (ours runs every frame). */
const COMPARE_AFTER_MS = 150;
const SAVE_AFTER_MS = 300;

export class Changes {
  /** A drag is going on: the comparison waits. */
  dragging = false;
  private saveTimer = 0;
  private compareTimer = 0;

  constructor(private kit: Kit<typeof schema>) {
    kit.onCleanup(() => this.stop());
  }

  changed(isDrag = false): void {
    this.dragging = isDrag;
    this.stop();
    if (!isDrag) return this.kit.changed();
    this.saveTimer = window.setTimeout(() => this.kit.changed({ redraw: false }), SAVE_AFTER_MS);
    this.compareTimer = window.setTimeout(() => ((this.dragging = false), this.kit.redraw()), COMPARE_AFTER_MS);
    this.kit.redraw();
  }

  private stop(): void {
    clearTimeout(this.saveTimer);
    clearTimeout(this.compareTimer);
  }
}
