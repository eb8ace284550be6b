// THE viewport: projection-plane coordinates (x_p, y_p) to framebuffer pixels, shared by every 3D
// page, the CLI renderers and the WebGL comparison paths.
//
// - The plane's origin (the gaze G) is at the centre of the framebuffer, x right, y up (window
//   coordinates, y up, as the Framebuffer's `index(x, y)`).
// - `halfExtent` plane units fit between the centre and the nearer edge: the visible range is
//   ±halfExtent along the shorter side, more along the longer one; pixels are square.
// - toPixel gives pixel coordinates in which an integer names a pixel's centre (what drawLine
//   rounds to): pixel (x, y) covers [x − 0.5, x + 0.5]. WebGL window coordinates are these + 0.5,
//   and WebGL normalised device coordinates are ndcX(vp, x_p) = x_p / vp.halfX (same for y).

export interface Viewport {
  readonly width: number;
  readonly height: number;
  /** Plane units from the centre to the nearer framebuffer edge. */
  readonly halfExtent: number;
  /** Pixels per plane unit. */
  readonly scale: number;
  /** Plane units from the centre to the left/right and to the top/bottom edge. */
  readonly halfX: number;
  readonly halfY: number;
}

export function makeViewport(width: number, height: number, halfExtent: number): Viewport {
  if (!(width > 0 && height > 0 && halfExtent > 0))
    throw new RangeError(`viewport needs a positive size and extent, not ${width}×${height}, ${halfExtent}`);
  const scale = Math.min(width, height) / 2 / halfExtent;
  return { width, height, halfExtent, scale, halfX: width / 2 / scale, halfY: height / 2 / scale };
}

/** Pixel x (integer = pixel centre) of plane coordinate x_p. */
export const pixelX = (vp: Viewport, xp: number): number => vp.width / 2 - 0.5 + xp * vp.scale;
/** Pixel y (y up, integer = pixel centre) of plane coordinate y_p. */
export const pixelY = (vp: Viewport, yp: number): number => vp.height / 2 - 0.5 + yp * vp.scale;

/** (x_p, y_p) to pixel coordinates (y up; integer = pixel centre), written into out. */
export function toPixel(vp: Viewport, xp: number, yp: number, out: number[] | Float64Array = [0, 0]): number[] | Float64Array {
  out[0] = pixelX(vp, xp);
  out[1] = pixelY(vp, yp);
  return out;
}

/** The inverse: pixel coordinates back to the projection plane. */
export function fromPixel(vp: Viewport, px: number, py: number): [number, number] {
  return [(px + 0.5 - vp.width / 2) / vp.scale, (py + 0.5 - vp.height / 2) / vp.scale];
}

/** WebGL normalised device coordinates of a plane point, for matching gl-matrix's perspective. */
export const ndcX = (vp: Viewport, xp: number): number => xp / vp.halfX;
export const ndcY = (vp: Viewport, yp: number): number => yp / vp.halfY;

/**
 * The vertical field of view (radians) and aspect that make gl-matrix's perspective(fovy, aspect,
 * near, far) put eye points where this viewport puts formula 5.9's projection, for a plane at H.
 */
export function glFrustum(vp: Viewport, H: number): { fovy: number; aspect: number } {
  return { fovy: 2 * Math.atan(vp.halfY / H), aspect: vp.width / vp.height };
}
