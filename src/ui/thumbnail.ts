// The small pictures on the home page's cards, drawn with a 2D canvas (no images to fetch). Each
// lab's picture is a `Thumbnail` in its labs/<id>/lab.ts; the shapes they share are here.

/** Draws a lab's picture into an s × s square (CSS pixels; the context is scaled to the screen). */
export type Thumbnail = (c: CanvasRenderingContext2D, s: number) => void;

/** Sizes `canvas` for the screen, paints the card's background and draws `picture` on it. */
export function drawThumbnail(canvas: HTMLCanvasElement, picture: Thumbnail): void {
  const s = 96;
  const dpr = Math.max(1, Math.round(devicePixelRatio || 1));
  canvas.width = s * dpr;
  canvas.height = s * dpr;
  const c = canvas.getContext('2d')!;
  c.setTransform(dpr, 0, 0, dpr, 0, 0);
  c.fillStyle = '#0f141b';
  c.fillRect(0, 0, s, s);
  picture(c, s);
}

/** A line from (x0, y0) to (x1, y1) with an arrow head at its end. */
export function arrow(c: CanvasRenderingContext2D, x0: number, y0: number, x1: number, y1: number): void {
  const a = Math.atan2(y1 - y0, x1 - x0);
  c.beginPath();
  c.moveTo(x0, y0);
  c.lineTo(x1, y1);
  c.lineTo(x1 - 9 * Math.cos(a - 0.4), y1 - 9 * Math.sin(a - 0.4));
  c.moveTo(x1, y1);
  c.lineTo(x1 - 9 * Math.cos(a + 0.4), y1 - 9 * Math.sin(a + 0.4));
  c.stroke();
}

/** The path through the points `p`, closed unless `close` is false (stroke or fill it after). */
export function poly(c: CanvasRenderingContext2D, p: number[][], close = true): void {
  c.beginPath();
  c.moveTo(p[0][0], p[0][1]);
  for (const q of p.slice(1)) c.lineTo(q[0], q[1]);
  if (close) c.closePath();
}

/** A wireframe cube, its back face shrunk when `perspective` (lab 5) and not (lab 4). */
export function cube(c: CanvasRenderingContext2D, s: number, perspective: boolean): void {
  const k = perspective ? 0.7 : 1;
  const f = [
    [0.2, 0.35],
    [0.65, 0.35],
    [0.65, 0.8],
    [0.2, 0.8],
  ].map(([x, y]) => [x * s, y * s]);
  const b = f.map(([x, y]) => [x * k + s * 0.2 + (1 - k) * s * 0.35, y * k - s * 0.15 + (1 - k) * s * 0.3]);
  c.strokeStyle = '#6ea0ff';
  c.lineWidth = 2;
  poly(c, f);
  c.stroke();
  poly(c, b);
  c.stroke();
  c.beginPath();
  for (let i = 0; i < 4; i++) {
    c.moveTo(f[i][0], f[i][1]);
    c.lineTo(b[i][0], b[i][1]);
  }
  c.stroke();
}
