// Editing the control polygon: the selected point, adding, moving and removing points, and a whole
// new list. Every edit marks the curve stale and tells the kit (a drag's moves are live changes;
// its end saves at once); the notice about the number of points belongs to the last refused edit and goes away
// with the next edit that succeeds.
import { MIN_POINTS, MAX_POINTS, type BezierKit } from './params.ts';
import type { CurveModel } from '../../geometry/curve-model.ts';

export class Editing {
  /** The selected control point, or null. */
  selected: number | null = null;
  /** Counts changes of the points or the selection (what the editors and the panel show). */
  revision = 0;

  constructor(
    private readonly kit: BezierKit,
    private readonly model: CurveModel,
  ) {}

  private get pts(): number[][] {
    return this.kit.p.pts;
  }

  /** Something the editors show changed (the selection, the body): draw them again. */
  touch(): void {
    this.revision++;
    this.kit.redraw();
  }

  select(i: number | null): void {
    this.selected = i;
    this.touch();
  }

  /** The points changed; `save` false: a drag still going on (a live change, saved at the kit's live rate). */
  edited(save = true): void {
    this.model.invalidate();
    this.revision++;
    this.kit.changed({ live: !save });
  }

  add(pt: number[]): boolean {
    if (this.pts.length >= MAX_POINTS) {
      this.kit.notice('count', `At most ${MAX_POINTS} control points.`, 'warn');
      return false;
    }
    this.kit.notice('count', null);
    this.pts.push(pt);
    this.selected = this.pts.length - 1;
    this.edited();
    return true;
  }

  /** A new point after the last one, at (x, y) with the last point's height. */
  addAt(x: number, y: number): boolean {
    return this.add([x, y, this.pts.length ? this.pts[this.pts.length - 1][2] : 0]);
  }

  remove(i: number): void {
    if (this.pts.length <= MIN_POINTS) {
      this.kit.notice('count', `A Bezier curve needs at least ${MIN_POINTS} control points; add one before removing this one.`, 'warn');
      return;
    }
    this.kit.notice('count', null);
    this.pts.splice(i, 1);
    this.selected = null;
    this.edited();
  }

  /** Point i moved to (u, v) along the two axes of a view. */
  move(i: number, axes: readonly [number, number], u: number, v: number, save: boolean): void {
    this.pts[i][axes[0]] = u;
    this.pts[i][axes[1]] = v;
    this.edited(save);
  }

  setCoord(i: number, c: number, v: number): void {
    this.pts[i][c] = v;
    this.edited();
  }

  /** A whole new control polygon (the point list, a file). */
  replace(pts: number[][]): void {
    this.kit.notice('count', null);
    this.kit.p.pts = pts;
    this.selected = null;
    this.edited();
  }

  /** The parameters were replaced from outside (a link, Back): a selection past the end goes. */
  linked(): void {
    if (this.selected !== null && this.selected >= this.pts.length) this.selected = null;
    this.edited(false);
  }
}
