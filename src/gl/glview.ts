// The WebGL2 canvas of a comparison view: the framebuffer's size, window coordinates that map
// pixel-exactly (pixel (x, y) has its centre at (x + 0.5, y + 0.5)), a read-back into a
// Framebuffer for diffs, and freeing the context. Programs and buffers: program.ts.
import { Framebuffer } from '../raster/framebuffer.ts';
import { sizeCanvas } from './canvas-size.ts';

export interface GlView {
  canvas: HTMLCanvasElement;
  gl: WebGL2RenderingContext;
  width: number;
  height: number;
}

/** A WebGL2 canvas, or an error message when WebGL2 is not available (the page says so). */
export function createGlView(width: number, height: number, label = 'WebGL view'): GlView | { error: string } {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  canvas.className = 'fb gl';
  canvas.setAttribute('aria-label', label);
  canvas.setAttribute('role', 'img');
  const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true, premultipliedAlpha: false, alpha: true });
  if (!gl) return { error: 'WebGL2 is not available in this browser, so the comparison view is off.' };
  gl.viewport(0, 0, width, height);
  return { canvas, gl, width, height };
}

/** Sets the CSS size of a GL canvas to match a CanvasView zoom (shrunk to a narrow box as ours is). */
export function setGlZoom(view: GlView, zoom: number): void {
  sizeCanvas(view.canvas, view.width, view.height, zoom);
}

/** Reads the GL canvas back into a Framebuffer (GL rows are bottom-up; ours top-down). */
export function readFramebuffer(view: GlView, out = new Framebuffer(view.width, view.height)): Framebuffer {
  const { gl, width, height } = view;
  const tmp = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, tmp);
  for (let glRow = 0; glRow < height; glRow++) {
    // GL row glRow is window row y = glRow, which is stored at out.rowStart(glRow).
    out.bytes.set(tmp.subarray(glRow * width * 4, (glRow + 1) * width * 4), out.rowStart(glRow) * 4);
  }
  return out;
}

/** Frees the context of a GL view when a page is left. */
export function disposeGlView(view: GlView): void {
  view.gl.getExtension('WEBGL_lose_context')?.loseContext();
}
