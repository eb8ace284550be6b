// The camera flight: the eye (or the gaze) at p(t) on the curve, the body drawn as a wireframe
// with the rear faces removed by the angle test (7.1), the status line, and the animation. While
// playing, each drawing advances t by speed × the time since the last frame and asks the kit for
// the next frame; the link is written at most once a second, with t rounded as the link keeps it.
import { pointInBody } from '../../geometry/inside.ts';
import type { Body } from '../../geometry/body.ts';
import type { BezierMethod } from '../../geometry/bezier.ts';
import { Framebuffer } from '../../raster/framebuffer.ts';
import { rgba } from '../../raster/color.ts';
import { CanvasView } from '../../ui/canvas-view.ts';
import { h } from '../../ui/dom.ts';
import { flightCamera, renderFlight, type Camera } from '../../view/flight.ts';
import { fmt, round4, type BezierKit } from './params.ts';
import type { CurveModel } from '../../geometry/curve-model.ts';
import type { Transport } from './editor-keys.ts';

const CAM = 480;
const COLORS = { background: rgba(16, 21, 28), body: rgba(125, 224, 160), path: rgba(70, 92, 128) };
/** Plane units from the centre of the camera view to its edge (the body fits [−1, 1]). */
const HALF_EXTENT = 2.2;

const mean = (xs: number[]) => (xs.reduce((a, b) => a + b, 0) / xs.length).toFixed(3);
const keep60 = (xs: number[], x: number) => (xs.push(x), xs.length > 60 && xs.shift());

export class Flight implements Transport {
  readonly cam: Camera = { eye: new Float64Array(3), gaze: new Float64Array(3) };
  readonly view: CanvasView;
  readonly status = h('p', { class: 'mono small-status', id: 'camera-status' });
  private readonly fb = new Framebuffer(CAM, CAM);
  private body: Body | null = null;
  private label = '';
  /** The body's edges as flat xyz pairs (the editors draw them faintly). */
  edges: Float64Array | null = null;
  private exact: number | null = null; // t while playing, before rounding
  private lastTime: number | null = null;
  private lastStatus = -Infinity;
  private frames = 0;
  private readonly times: number[] = [];
  private readonly tickTimes: number[] = [];
  /** Told after play or pause (the button shows it). */
  onPlay: (on: boolean) => void = () => {};

  constructor(
    private readonly kit: BezierKit,
    private readonly model: CurveModel,
  ) {
    this.view = new CanvasView(this.fb, {
      label: 'the camera view: the body seen from the eye',
      toolbar: true,
      exportName: 'icg-bezier-camera.png',
      zooms: [1, 2],
    });
    this.view.canvas.id = 'camera-view';
  }

  get playing(): boolean {
    return this.kit.p.play;
  }
  get t(): number {
    return this.kit.p.t;
  }

  setBody(b: Body, label: string): void {
    this.body = b;
    this.label = label;
    const E = b.edges,
      v = b.vertices;
    const edges = new Float64Array(E.length * 3);
    for (let k = 0; k < E.length; k++) edges.set(v.subarray(E[k] * 3, E[k] * 3 + 3), k * 3);
    this.edges = edges;
  }

  /** t from the user (the slider, Home / End): the clock starts again from there. */
  setT(t: number): void {
    this.kit.p.t = t;
    this.exact = this.lastTime = null;
    this.kit.changed();
  }

  toggle(): void {
    this.setPlaying(!this.kit.p.play);
  }

  setPlaying(on: boolean): void {
    const p = this.kit.p;
    if (on && !p.loop && p.t >= 1) p.t = 0; // play again from the start
    p.play = on;
    this.exact = this.lastTime = null;
    this.lastStatus = -Infinity; // a pause shows the status of the frame it stopped at
    this.onPlay(on);
    this.kit.changed();
  }

  /** The parameters came from a link: the clock starts again. */
  linked(): void {
    this.exact = this.lastTime = null;
    this.onPlay(this.kit.p.play);
  }

  /** One frame: t moves on while playing, then the camera view and the status are drawn. */
  draw(): void {
    const p = this.kit.p;
    const now = performance.now();
    if (p.play) this.advance(now);
    this.drawCamera(now);
    if (p.play) this.kit.changed({ live: true }); // the next frame; the link is saved at the kit's live rate
  }

  /** Records how long a whole frame took (camera and editors), for the benchmark. */
  frameTime(ms: number): void {
    keep60(this.tickTimes, ms);
    this.view.canvas.dataset.tickMs = mean(this.tickTimes);
  }

  private advance(now: number): void {
    const p = this.kit.p;
    if (this.lastTime !== null) {
      let t = (this.exact ?? p.t) + (p.speed * (now - this.lastTime)) / 1000;
      if (t >= 1 && p.loop) t -= Math.floor(t);
      else if (t >= 1) {
        t = 1;
        p.play = false;
        this.onPlay(false);
        this.kit.changed({ redraw: false });
      }
      this.exact = t;
      p.t = round4(t); // what the link stores, so a reload shows this frame
    }
    this.lastTime = now;
  }

  private drawCamera(now: number): void {
    const p = this.kit.p;
    const cam = this.cam;
    flightCamera(this.model.curve, p.t, p.method as BezierMethod, p.moving as 'eye' | 'gaze', p.moving === 'eye' ? p.gaze : p.eye, cam);
    const body = this.body;
    if (!body) return;
    const r = renderFlight(this.fb, body, cam, HALF_EXTENT, COLORS, p.path ? this.model.samples : null);
    this.view.present();
    keep60(this.times, performance.now() - now);
    const c = this.view.canvas;
    c.dataset.frames = String(++this.frames);
    c.dataset.ms = mean(this.times);
    // While flying, the status text (and its inside test, ray casting for the bunny) is
    // refreshed ten times a second: re-laying out text every frame costs more than the drawing.
    if (p.play && now - this.lastStatus < 100) return;
    this.lastStatus = now;
    const e = cam.eye;
    const where = `eye (${fmt(e[0])}, ${fmt(e[1])}, ${fmt(e[2])})`;
    if (!r.ok) {
      this.status.textContent = `${where}: ${r.error}.`;
      return;
    }
    const inside = pointInBody(body, e).verdict !== 'outside';
    this.status.textContent =
      `${this.label} · ${where} · H = ${fmt(r.H)} · faces drawn ${r.visible} of ${r.faces} (${r.faces - r.visible} rear faces removed by the angle test)` +
      (inside ? ' · the eye is inside the body!' : '');
    this.status.classList.toggle('bad', inside);
  }
}
