// The CSS size of a pixel canvas (ours in a CanvasView, or WebGL's beside it) at a zoom. The
// framebuffer keeps its size; only the CSS box scales. Up to FIT_ZOOM the canvas shrinks to the
// width its box has (a phone shows the whole picture, to draw on with a finger); a larger zoom is
// asked for to see single pixels, so it keeps its size and scrolls inside its own box.

/** The largest zoom that shrinks to fit a narrow box (the pages open at 1× or 2×). */
const FIT_ZOOM = 2;

/** Sizes `canvas` (width × height pixels) in CSS for `zoom`: exact, or at most its box's width. */
export function sizeCanvas(canvas: HTMLCanvasElement, width: number, height: number, zoom: number): void {
  const s = canvas.style;
  s.width = `${width * zoom}px`;
  if (zoom <= FIT_ZOOM) {
    s.maxWidth = '100%';
    s.height = 'auto'; // the canvas's own aspect ratio
  } else {
    s.maxWidth = 'none';
    s.height = `${height * zoom}px`;
  }
}
