// A small picture of triangle ABC and point T: the view along the axis the triangle's normal is
// closest to (so the triangle is never seen edge-on), scaled to fit. With `weights` (the
// step-through's last step) T is joined to the corners and each sub-triangle carries its weight:
// t1 the one opposite A (T B C), t2 opposite B, t3 opposite C.
import * as vec3 from '../../math/vec3.ts';
import { formatNumber } from '../../math/common.ts';

export function drawTriangle(
  canvas: HTMLCanvasElement,
  A: number[],
  B: number[],
  C: number[],
  T: number[],
  weights: readonly number[] | null = null,
): void {
  const c = canvas.getContext('2d')!;
  const W = canvas.width,
    H = canvas.height;
  c.clearRect(0, 0, W, H);
  c.fillStyle = '#fbfcfe';
  c.fillRect(0, 0, W, H);
  const n = vec3.cross([0, 0, 0], vec3.subtract([0, 0, 0], B, A), vec3.subtract([0, 0, 0], C, A));
  const drop = [0, 1, 2].reduce((best, i) => (Math.abs(n[i]) > Math.abs(n[best]) ? i : best), 2);
  const axes = [0, 1, 2].filter((i) => i !== drop);
  const pts = [A, B, C, T].map((p) => [p[axes[0]], p[axes[1]]]);
  const xs = pts.map((p) => p[0]),
    ys = pts.map((p) => p[1]);
  const minX = Math.min(...xs),
    maxX = Math.max(...xs),
    minY = Math.min(...ys),
    maxY = Math.max(...ys);
  const span = Math.max(maxX - minX, maxY - minY, 1e-9);
  const s = (Math.min(W, H) - 50) / span;
  const ox = W / 2 - ((minX + maxX) / 2) * s,
    oy = H / 2 + ((minY + maxY) / 2) * s;
  const P = pts.map(([x, y]) => [ox + x * s, oy - y * s]);
  if (!P.every(([x, y]) => Number.isFinite(x) && Number.isFinite(y))) return;
  c.fillStyle = 'rgba(36,88,198,0.15)';
  c.strokeStyle = '#2458c6';
  c.lineWidth = 2;
  c.beginPath();
  c.moveTo(P[0][0], P[0][1]);
  c.lineTo(P[1][0], P[1][1]);
  c.lineTo(P[2][0], P[2][1]);
  c.closePath();
  c.fill();
  c.stroke();
  if (weights) drawWeights(c, P, weights);
  c.font = '13px system-ui, sans-serif';
  ['A', 'B', 'C'].forEach((name, i) => {
    c.fillStyle = '#2458c6';
    c.fillText(name, P[i][0] + 5, P[i][1] - 5);
  });
  c.fillStyle = '#b3261e';
  c.beginPath();
  c.arc(P[3][0], P[3][1], 4, 0, 7);
  c.fill();
  c.fillText('T', P[3][0] + 6, P[3][1] + 14);
  c.fillStyle = '#5b6675';
  c.fillText(`view along ${'xyz'[drop]}: ${'xyz'[axes[0]]} right, ${'xyz'[axes[1]]} up`, 8, H - 8);
}

/** T joined to the corners (dashed) and t_i written in the sub-triangle opposite corner i. */
function drawWeights(c: CanvasRenderingContext2D, P: number[][], w: readonly number[]): void {
  const [, , , T] = P;
  c.save();
  c.strokeStyle = '#b3261e';
  c.lineWidth = 1.5;
  c.setLineDash([4, 3]);
  for (let i = 0; i < 3; i++) {
    c.beginPath();
    c.moveTo(T[0], T[1]);
    c.lineTo(P[i][0], P[i][1]);
    c.stroke();
  }
  c.setLineDash([]);
  c.font = '600 12px system-ui, sans-serif';
  c.textAlign = 'center';
  for (let i = 0; i < 3; i++) {
    const [u, v] = [0, 1, 2].filter((j) => j !== i);
    const x = (T[0] + P[u][0] + P[v][0]) / 3,
      y = (T[1] + P[u][1] + P[v][1]) / 3;
    const text = `t${i + 1} = ${formatNumber(w[i], 3)}`;
    const width = c.measureText(text).width;
    c.fillStyle = 'rgba(255,255,255,0.85)';
    c.fillRect(x - width / 2 - 2, y - 10, width + 4, 14);
    c.fillStyle = '#7a1f14';
    c.fillText(text, x, y);
  }
  c.restore();
}
