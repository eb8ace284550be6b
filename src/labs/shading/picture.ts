// Lab 7's three panels: our rasterizer's image (with the minimax rectangle and the light's
// marker drawn over it), WebGL's image of the same scene, and where the two differ.
import { Framebuffer } from '../../raster/framebuffer.ts';
import { rgba } from '../../raster/color.ts';
import { diffFramebuffers, type DiffResult } from '../../raster/diff.ts';
import { renderScene, type SceneBody, type SceneOptions, type SceneStats, type ShadingMode } from '../../shading/render.ts';
import { readFramebuffer, setGlZoom } from '../../gl/glview.ts';
import { createMeshRenderer, type MeshRenderer } from '../../gl/mesh-renderer.ts';
import { CanvasView } from '../../ui/canvas-view.ts';
import { h, clear } from '../../ui/dom.ts';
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
  private glFb: Framebuffer;
  private diffFb: Framebuffer;
  readonly ours: CanvasView;
  readonly diffView: CanvasView;
  readonly glBox = h('div', { id: 'shading-gl-box' });
  readonly glFigure = h('figure', {}, h('figcaption', { text: 'WebGL: gl-matrix lookAt + perspective, GLSL shading' }), this.glBox);
  readonly diffFigure: HTMLElement;
  private mesh: MeshRenderer | null = null;
  private scene: SceneBody | null = null;
  lastStats: SceneStats | null = null;
  lastDiff: DiffResult | null = null;

  constructor(size: number) {
    this.fb = new Framebuffer(size, size, { depth: true });
    this.glFb = new Framebuffer(size, size);
    this.diffFb = new Framebuffer(size, size);
    this.ours = new CanvasView(this.fb, {
      label: 'our rasterizer',
      exportName: 'icg-shading.png',
      zooms: [1, 2],
      // the zoom of our view sets the other two panels' (CSS size only)
      onZoom: (z) => {
        if (this.mesh) setGlZoom(this.mesh.view, z);
        this.diffView.setZoom(z);
      },
    });
    this.ours.canvas.id = 'shading-ours';
    this.diffView = new CanvasView(this.diffFb, {
      label: 'difference between ours and WebGL',
      exportName: 'icg-shading-diff.png',
      zooms: [1, 2],
    });
    this.diffView.canvas.id = 'shading-diff';
    this.diffFigure = h(
      'figure',
      { id: 'shading-diff-figure' },
      h('figcaption', { text: 'difference (magenta: > 2/255)' }),
      this.diffView.element,
    );
  }

  /** The three figures side by side, and `more` after them (the walk's z-buffer). */
  views(...more: HTMLElement[]): HTMLElement {
    return h(
      'div',
      { class: 'views' },
      h('figure', {}, h('figcaption', { text: 'ours: software rasterizer, z-buffer' }), this.ours.element),
      this.glFigure,
      this.diffFigure,
      ...more,
    );
  }

  /** Builds (or removes) the WebGL side. */
  setupGl(on: boolean, size: number): void {
    this.mesh?.dispose();
    this.mesh = null;
    clear(this.glBox);
    this.glFigure.hidden = !on;
    this.diffFigure.hidden = !on;
    if (!on) return;
    const r = createMeshRenderer(size, size);
    if (!r.ok) {
      this.glBox.append(h('p', { class: 'notice warn', text: r.error }));
      return;
    }
    this.mesh = r.value;
    this.mesh.view.canvas.id = 'shading-gl-canvas';
    setGlZoom(this.mesh.view, this.ours.zoom);
    this.glBox.append(this.mesh.view.canvas);
    if (this.scene) this.mesh.setBody(this.scene);
  }

  resize(size: number, gl: boolean): void {
    this.fb = new Framebuffer(size, size, { depth: true });
    this.glFb = new Framebuffer(size, size);
    this.diffFb = new Framebuffer(size, size);
    this.ours.setFramebuffer(this.fb);
    this.diffView.setFramebuffer(this.diffFb);
    this.setupGl(gl, size);
  }

  setBody(scene: SceneBody): void {
    this.scene = scene;
    this.mesh?.setBody(scene);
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
    this.ours.present();
    let glError: string | null = null;
    if (!st.ok || !compare || !this.mesh) return { st, ms, compared: false, glError };
    const r = this.mesh.render(o, st.visible);
    if (!r.ok) {
      glError = r.error;
      this.lastDiff = null;
    } else {
      readFramebuffer(this.mesh.view, this.glFb);
      this.lastDiff = diffFramebuffers(this.fb, this.glFb, { tolerance: 2, out: this.diffFb, listLimit: 0 });
    }
    this.diffView.present();
    return { st, ms, compared: true, glError };
  }

  dispose(): void {
    this.mesh?.dispose();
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
