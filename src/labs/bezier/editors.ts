// The two editor views of the control polygon: the top view (x, y), where a click adds a point,
// and the side view (x, z), which shows and edits the heights. Dragging a point moves it in the
// view's plane (the link is written when the drag ends).
import { EditorView, type EditorScene } from './editor-view.ts';
import type { Editing } from './editing.ts';
import type { CurveModel } from '../../geometry/curve-model.ts';
import type { BezierKit } from './params.ts';
import type { Camera } from '../../view/flight.ts';

/** What the editors draw besides the curve: the camera's marker, the body's edges, the keyboard cursor. */
export interface EditorExtras {
  cam: Camera;
  bodyEdges(): Float64Array | null;
  /** The keyboard cursor of the top view, while it is drawn. */
  cursor(): [number, number] | null;
}

export interface Editors {
  top: EditorView;
  side: EditorView;
  readonly isDragging: boolean;
  /** Draws both views again (the lines and the handles). */
  draw(): void;
  /** Draws only the handles and markers (the camera moved, the curve did not). */
  drawOverlay(): void;
}

export function editors(kit: BezierKit, model: CurveModel, ed: Editing, extras: EditorExtras): Editors {
  const p = kit.p;
  const view = (
    axes: [number, number],
    range: [number, number, number, number],
    height: number,
    label: string,
    onAdd?: (u: number, v: number) => void,
  ) =>
    new EditorView(
      axes,
      range,
      480,
      height,
      label,
      { onSelect: (i) => ed.select(i), onDrag: (i, u, v) => ed.move(i, axes, u, v, false), onDragEnd: () => kit.changed(), onAdd },
      kit.signal,
    );
  const top = view([0, 1], [-8, 8, -8, 8], 480, 'top view of the curve (x right, y up): click to add a point, drag to move one', (u, v) =>
    ed.addAt(u, v),
  );
  const side = view([0, 2], [-8, 8, -3, 5], 240, 'side view of the curve (x right, z up): drag a point to change its height');
  top.view.canvas.id = 'top-view';
  side.view.canvas.id = 'side-view';

  const scene: EditorScene = {
    points: model.points,
    curve: model.samples,
    selected: null,
    eye: null,
    gaze: null,
    moving: 'eye',
    bodyEdges: null,
  };
  const update = () => {
    scene.cursor = extras.cursor();
    scene.points = model.points;
    scene.curve = model.samples;
    scene.selected = ed.selected;
    scene.eye = extras.cam.eye;
    scene.gaze = extras.cam.gaze;
    scene.moving = p.moving as 'eye' | 'gaze';
    scene.bodyEdges = extras.bodyEdges();
  };
  return {
    top,
    side,
    get isDragging() {
      return top.isDragging || side.isDragging;
    },
    draw() {
      update();
      top.draw(scene);
      side.draw(scene);
    },
    drawOverlay() {
      update();
      top.view.drawOverlay();
      side.view.drawOverlay();
    },
  };
}
