// Lab 7's changes: while dragging only our image follows (every frame); WebGL and the difference
// catch up when the pointer rests for a moment or is released — SwiftShader's frame and the
// read-back would otherwise cost more than a frame. The drag's moves are the kit's live changes
// (saved at most every LIVE_SAVE_MS), its release a plain change (saved at once).
import type { Kit } from '../../app/page-kit.ts';
import type { schema } from './params.ts';

/** While dragging, the WebGL comparison runs once the pointer has rested this long (ours runs every frame). */
const REST_MS = 150;

export class Changes {
  /** A drag is going on: the comparison waits. */
  dragging = false;
  private restTimer = 0;

  constructor(private kit: Kit<typeof schema>) {
    kit.onCleanup(() => this.stop());
  }

  /** The parameters changed; `isDrag`: by a drag still going on (the pointer is down). */
  changed(isDrag = false): void {
    this.dragging = isDrag;
    this.stop();
    if (!isDrag) return this.kit.changed();
    this.restTimer = window.setTimeout(() => ((this.dragging = false), this.kit.redraw()), REST_MS);
    this.kit.changed({ live: true });
  }

  private stop(): void {
    clearTimeout(this.restTimer);
  }
}
