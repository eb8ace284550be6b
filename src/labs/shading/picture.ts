// Lab 7's three panels: our rasterizer's image (with the minimax rectangle and the light's
// marker drawn over it), WebGL's image of the same scene, and where the two differ.
import { Framebuffer } from '../../raster/framebuffer.ts';
import { rgba } from '../../raster/color.ts';
import type { DiffResult } from '../../raster/diff.ts';
import { renderScene, type SceneBody, type SceneOptions, type SceneStats, type ShadingMode } from '../../shading/render.ts';
import { createMeshRenderer, type MeshRenderer } from '../../gl/mesh-renderer.ts';
import type { CanvasView, CanvasViewOptions } from '../../ui/canvas-view.ts';
import { ComparisonView } from '../../ui/comparison.ts';
import { h } from '../../ui/dom.ts';
import { lightingOf, type Params } from './params.ts';
import type { Interaction } from './interaction.ts';

export const BACKGROUND = rgba(28, 30, 38);
export const WIRE = rgba(235, 235, 235);

/** The scene options of the page's values. */
export function sceneOptions(p: Params): SceneOptions {
  return {
    eye: p.eye,
    gaze: p.gaze,
    mode: p.mode as ShadingMode,
    lighting: lightingOf(p),
    backFaces: p.backfaces as SceneOptions['backFaces'],
    zBuffer: p.zbuffer,
    perspectiveCorrect: p.persp,
    halfExtent: p.extent,
    background: BACKGROUND,
    wireColor: WIRE,
  };
}

export class ShadingPicture {
  fb: Framebuffer;
  /** Ours, WebGL's (gl-matrix lookAt + perspective, GLSL shading) and where they differ. */
  readonly comparison: ComparisonView<MeshRenderer>;
  private scene: SceneBody | null = null;
  private next: { o: SceneOptions; visible: Uint8Array } | null = null;
  private glError: string | null = null;
  lastStats: SceneStats | null = null;
  lastDiff: DiffResult | null = null;

  /** `bound`: the link's zoom and grid for our panel, and where the toolbar writes them back. */
  constructor(
    size: number,
    signal = new AbortController().signal,
    bound: Pick<CanvasViewOptions, 'zoom' | 'grid' | 'onZoom' | 'onGrid'> = {},
  ) {
    this.fb = new Framebuffer(size, size, { depth: true });
    this.comparison = new ComparisonView<MeshRenderer>({
      display: this.fb,
      view: { label: 'our rasterizer', exportName: 'icg-shading.png', zooms: [1, 2], ...bound },
      renderer: null,
      policy: { kind: 'tolerance', perChannel: 2 },
      compare: (mesh) => this.compareWith(mesh),
      listLimit: 0,
      captions: { ours: 'software rasterizer, z-buffer', gl: 'gl-matrix lookAt + perspective, GLSL shading' },
      ids: { ours: 'shading-ours', gl: 'shading-gl-canvas', diff: 'shading-diff' },
      signal,
    });
  }

  /** Our view: the pointer, the keys and the overlays are on it. */
  get ours(): CanvasView {
    return this.comparison.ours;
  }
  get diffView(): CanvasView {
    return this.comparison.diffView;
  }

  /** The three figures side by side, and `more` after them (the walk's z-buffer). */
  views(...more: HTMLElement[]): HTMLElement {
    const f = this.comparison.figures;
    return h('div', { class: 'comparison views' }, f.ours, f.gl, f.diff, ...more);
  }

  /** Builds (or removes) the WebGL side; the old renderer is freed. */
  setupGl(on: boolean, size: number): void {
    this.comparison.setRenderer(on ? createMeshRenderer(size, size) : null);
    if (this.scene) this.comparison.renderer?.setBody(this.scene);
  }

  resize(size: number, gl: boolean): void {
    this.fb = new Framebuffer(size, size, { depth: true });
    this.comparison.setDisplay(this.fb);
    this.setupGl(gl, size);
  }

  setBody(scene: SceneBody): void {
    this.scene = scene;
    this.comparison.renderer?.setBody(scene);
  }

  /** The scene being drawn (the step-through draws its stages from it). */
  get sceneBody(): SceneBody | null {
    return this.scene;
  }

  get hasScene(): boolean {
    return this.scene !== null;
  }

  /** Our image; with `compare` also WebGL's and the difference. */
  render(o: SceneOptions, compare: boolean): { st: SceneStats; ms: number; compared: boolean; glError: string | null } {
    const t0 = performance.now();
    const st = renderScene(this.fb, this.scene!, o);
    const ms = performance.now() - t0;
    this.lastStats = st;
    if (!st.ok || !compare || !this.comparison.renderer) {
      this.comparison.update('ours');
      return { st, ms, compared: false, glError: null };
    }
    this.next = { o, visible: st.visible };
    const r = this.comparison.update('now'); // the page's drags wait for the rest themselves (changes.ts)
    this.lastDiff = r.state === 'done' ? r.diff : null;
    return { st, ms, compared: r.state !== 'waiting', glError: this.glError };
  }

  /** WebGL's image of the scene our image was drawn from, read back (null when WebGL could not draw it). */
  private compareWith(mesh: MeshRenderer): { ours: Framebuffer } | null {
    const n = this.next;
    if (!n) return null;
    const r = mesh.render(n.o, n.visible);
    this.glError = r.ok ? null : r.error;
    return r.ok ? { ours: this.fb } : null;
  }

  /** Frees WebGL's side (the page is left). */
  dispose(): void {
    this.comparison.setRenderer(null);
  }

  /** The minimax rectangle and the light's marker over our image. */
  addOverlay(p: Params, interaction: () => Interaction): void {
    const ours = this.ours;
    ours.addOverlay((o) => {
      const st = this.lastStats;
      if (p.minimax && st && st.ok && st.minimax) {
        const r = st.minimax;
        const [x0, y0] = ours.toCss(r.x0, r.y1 + 1),
          [x1, y1] = ours.toCss(r.x1 + 1, r.y0);
        o.save();
        o.setLineDash([5, 4]);
        o.strokeStyle = '#57d9ff';
        o.lineWidth = 1.5;
        o.strokeRect(x0, y0, x1 - x0, y1 - y0);
        o.restore();
      }
      const m = interaction().lightMarker();
      ours.canvas.dataset.light = m ? `${m[0].toFixed(1)},${m[1].toFixed(1)}` : '';
      // beyond the circle where the light is at the side (half-way to the corners) it is behind the body: a hollow marker
      const [cx, cy] = ours.toCss(this.fb.width / 2, this.fb.height / 2);
      const side = Math.hypot(cx, cy) / 2;
      const behind = !!m && Math.hypot(m[0] - cx, m[1] - cy) > side;
      ours.canvas.dataset.lightSide = m ? (behind ? 'behind' : 'front') : '';
      if (interaction().draggingLight()) {
        o.save();
        o.setLineDash([4, 5]);
        o.strokeStyle = 'rgba(255, 216, 61, 0.6)';
        o.lineWidth = 1;
        o.beginPath();
        o.arc(cx, cy, side, 0, 2 * Math.PI);
        o.stroke();
        o.restore();
      }
      if (m) {
        o.beginPath();
        o.arc(m[0], m[1], 7, 0, 2 * Math.PI);
        if (!behind) {
          o.fillStyle = '#ffd83d';
          o.fill();
        }
        o.strokeStyle = behind ? '#ffd83d' : '#6b5200';
        o.lineWidth = behind ? 2.5 : 1.5;
        o.stroke();
      }
    });
  }
}
