// Lab 5's two views of one scene: ours (Bresenham lines into a framebuffer, T and P of 5.3) and
// WebGL's (gl.LINES with gl-matrix lookAt + perspective matched to our H and viewport). Both draw
// the same list of scene vertices and segments: the three axes first, then the body or the polygon.
import type { Body } from '../../geometry/body.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { rgba } from '../../raster/color.ts';
import type { CanvasView, CanvasViewOptions } from '../../ui/canvas-view.ts';
import { ComparisonView } from '../../ui/comparison.ts';
import { createGlLines, type GlLines } from '../../gl/lines.ts';
import { glMatrices, type GlMatrices } from '../../view/gl-matrices.ts';
import { viewTransform, type ViewResult } from '../../view/transform.ts';
import { makeViewport, type Viewport } from '../../view/viewport.ts';
import { drawWireframe, drawSceneSegment } from '../../view/wireframe.ts';

/** The size of both views (ours and WebGL's), in pixels. */
export const VIEW_WIDTH = 400,
  VIEW_HEIGHT = 340;
const BG = rgba(255, 255, 255),
  SHAPE = rgba(36, 88, 198);
const AXES = [rgba(200, 50, 50), rgba(30, 140, 60), rgba(140, 60, 200)];
const toGl = (c: number): [number, number, number, number] => [(c & 255) / 255, ((c >>> 8) & 255) / 255, ((c >>> 16) & 255) / 255, 1];
/** The first scene vertex that is not an axis point (the origin and the three unit points). */
export const FIRST_SHAPE_VERTEX = 4;

/** Scene vertices (x y z) and segments (index pairs) of what is drawn. */
export interface Scene {
  verts: Float64Array;
  segs: Uint32Array;
}

/** What the views show: the eye, the gaze, the polygon, the plane's half-width. */
export interface SceneParams {
  eye: number[];
  gaze: number[];
  poly: number[];
  extent: number;
}

/** The drawn projection: T and its factors, the viewport, WebGL's matrices and the scene. */
export type Drawn =
  { ok: true; view: Extract<ViewResult, { ok: true }>; vp: Viewport; glm: GlMatrices; scene: Scene } | { ok: false; error: string };

/** The axes (4 vertices, 3 segments) and then the body's edges, or the closed polygon. */
function sceneGeometry(body: Body | null, poly: readonly number[]): Scene {
  const axes = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1];
  const shape = body ? body.vertices : poly;
  const verts = new Float64Array(12 + shape.length);
  verts.set(axes);
  verts.set(shape, 12);
  const n = poly.length / 3;
  const segs = new Uint32Array(6 + (body ? body.edges.length : 2 * n));
  segs.set([0, 1, 0, 2, 0, 3]);
  if (body) for (let i = 0; i < body.edges.length; i++) segs[6 + i] = body.edges[i] + FIRST_SHAPE_VERTEX;
  else
    for (let i = 0; i < n; i++) {
      segs[6 + 2 * i] = FIRST_SHAPE_VERTEX + i;
      segs[7 + 2 * i] = FIRST_SHAPE_VERTEX + ((i + 1) % n);
    }
  return { verts, segs };
}

export class ProjectionPicture {
  readonly fb = new Framebuffer(VIEW_WIDTH, VIEW_HEIGHT);
  /** Ours, WebGL's (gl.LINES through lookAt + perspective) and where they differ. */
  readonly comparison: ComparisonView<GlLines>;
  /** What the WebGL view holds, the body or the polygon's numbers (uploaded again when it changes). */
  private uploaded: Body | string | null = null;
  /** What WebGL draws next: its matrices and the scene (null: T cannot be built, the view stays blank). */
  private next: { glm: GlMatrices; scene: Scene; key: Body | string } | null = null;

  /** `bound`: the link's zoom and grid for our panel, and where the toolbar writes them back. */
  constructor(gl: boolean, signal: AbortSignal, bound: Pick<CanvasViewOptions, 'zoom' | 'grid' | 'onZoom' | 'onGrid'> = {}) {
    this.comparison = new ComparisonView<GlLines>({
      display: this.fb,
      view: { label: 'our projection (Bresenham lines)', exportName: 'icg-projection.png', zooms: [1, 2], ...bound },
      renderer: gl ? createGlLines(VIEW_WIDTH, VIEW_HEIGHT) : { ok: false, error: 'The WebGL view is switched off.' },
      policy: { kind: 'exact' },
      live: (r) => this.drawGl(r),
      compare: (r) => (this.drawGl(r), { ours: this.fb }),
      captions: { ours: 'Bresenham lines through T and P', gl: 'gl.LINES through gl-matrix lookAt and perspective' },
      ids: { ours: 'proj-canvas', gl: 'gl-canvas', diff: 'proj-diff-canvas' },
      signal,
    });
  }

  /** Our view (the step-through draws its stages into it). */
  get view(): CanvasView {
    return this.comparison.ours;
  }
  get lines(): GlLines | null {
    return this.comparison.renderer;
  }

  /** The views the eye orbits from: ours and, when there is one, WebGL's. */
  get canvases(): HTMLElement[] {
    return [this.view.canvas, ...(this.lines ? [this.lines.view.canvas] : [])];
  }

  /** The scene through T and P in both views; both stay blank when T cannot be built. */
  draw(p: SceneParams, body: Body | null): Drawn {
    const v = viewTransform(p.eye, p.gaze);
    this.fb.clear(BG);
    if (!v.ok) {
      this.next = null;
      this.comparison.update();
      return v;
    }
    const { T, H } = v;
    const vp = makeViewport(VIEW_WIDTH, VIEW_HEIGHT, p.extent);
    const scene = sceneGeometry(body, p.poly);
    const { verts, segs } = scene;
    for (let a = 0; a < 3; a++) drawSceneSegment(this.fb, T, H, vp, 0, 0, 0, +(a === 0), +(a === 1), +(a === 2), AXES[a]);
    if (body) drawWireframe(this.fb, body, T, H, vp, SHAPE);
    else
      for (let i = 6; i < segs.length; i += 2) {
        const a = segs[i] * 3,
          b = segs[i + 1] * 3;
        drawSceneSegment(this.fb, T, H, vp, verts[a], verts[a + 1], verts[a + 2], verts[b], verts[b + 1], verts[b + 2], SHAPE);
      }
    const glm = glMatrices(p.eye, p.gaze, H, vp);
    this.next = { glm, scene, key: body ?? p.poly.join(',') };
    this.comparison.update();
    return { ok: true, view: v, vp, glm, scene };
  }

  /** The same scene by WebGL: the axes, then the body or the polygon. */
  private drawGl(r: GlLines): void {
    r.clear([1, 1, 1]);
    const n = this.next;
    if (!n) return;
    if (n.key !== this.uploaded) {
      r.setGeometry(n.scene.verts, n.scene.segs);
      this.uploaded = n.key;
    }
    for (let a = 0; a < 3; a++) r.draw(n.glm, toGl(AXES[a]), a * 2, 2);
    r.draw(n.glm, toGl(SHAPE), 6, n.scene.segs.length - 6);
  }
}
