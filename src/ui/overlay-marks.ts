// Marks that several overlays draw the same way (the eye's view direction on #/bezier's editors,
// the parity test's ray on #/body): written once here.

/** A dashed line from (x0, y0) to (x1, y1) in CSS pixels; the dash is reset after it. */
export function dashedLine(
  o: CanvasRenderingContext2D,
  [x0, y0]: readonly [number, number],
  [x1, y1]: readonly [number, number],
  style: { color: string; width: number; dash: readonly number[] },
): void {
  o.strokeStyle = style.color;
  o.lineWidth = style.width;
  o.setLineDash(style.dash as number[]);
  o.beginPath();
  o.moveTo(x0, y0);
  o.lineTo(x1, y1);
  o.stroke();
  o.setLineDash([]);
}
