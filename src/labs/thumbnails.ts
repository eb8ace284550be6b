// The small pictures on the home page's cards, drawn with a 2D canvas (no images to fetch).
type Draw = (c: CanvasRenderingContext2D, s: number) => void;

const pictures: Record<string, Draw> = {
  vectors(c, s) {
    c.strokeStyle = '#6ea0ff';
    c.lineWidth = 3;
    arrow(c, s * 0.2, s * 0.8, s * 0.8, s * 0.55);
    c.strokeStyle = '#ffb454';
    arrow(c, s * 0.2, s * 0.8, s * 0.45, s * 0.2);
    c.strokeStyle = '#7be0a0';
    arrow(c, s * 0.2, s * 0.8, s * 0.85, s * 0.15);
  },
  line(c, s) {
    c.fillStyle = '#6ea0ff';
    const n = 12,
      cell = s / n;
    const dx = 9,
      dy = -6;
    let x = 1,
      y = 10,
      e = 2 * -dy - dx;
    for (let i = 0; i <= dx; i++) {
      c.fillRect(x * cell + 1, y * cell + 1, cell - 2, cell - 2);
      if (e >= 0) {
        y -= 1;
        e -= 2 * dx;
      }
      x++;
      e += 2 * -dy;
    }
  },
  polygon(c, s) {
    c.fillStyle = '#2f7d4f';
    c.strokeStyle = '#7be0a0';
    c.lineWidth = 2;
    poly(
      c,
      [
        [0.17, 0.45],
        [0.45, 0.1],
        [0.85, 0.5],
        [0.3, 0.9],
      ].map(([x, y]) => [x * s, y * s]),
    );
    c.fill();
    c.stroke();
  },
  body(c, s) {
    cube(c, s, false);
  },
  projection(c, s) {
    cube(c, s, true);
  },
  bezier(c, s) {
    c.strokeStyle = '#55606e';
    c.lineWidth = 1.5;
    const p = [
      [0.1, 0.85],
      [0.25, 0.1],
      [0.75, 0.1],
      [0.9, 0.8],
    ].map(([x, y]) => [x * s, y * s]);
    poly(c, p, false);
    c.stroke();
    c.strokeStyle = '#ffb454';
    c.lineWidth = 3;
    c.beginPath();
    c.moveTo(p[0][0], p[0][1]);
    c.bezierCurveTo(p[1][0], p[1][1], p[2][0], p[2][1], p[3][0], p[3][1]);
    c.stroke();
    c.fillStyle = '#fff';
    for (const [x, y] of p) {
      c.beginPath();
      c.arc(x, y, 3.5, 0, 7);
      c.fill();
    }
  },
  shading(c, s) {
    const g = c.createRadialGradient(s * 0.38, s * 0.35, s * 0.05, s * 0.5, s * 0.5, s * 0.42);
    g.addColorStop(0, '#ffffff');
    g.addColorStop(1, '#2a3340');
    c.fillStyle = g;
    c.beginPath();
    c.arc(s * 0.5, s * 0.5, s * 0.38, 0, 7);
    c.fill();
  },
  fractals(c, s) {
    const img = c.createImageData(s, s);
    for (let py = 0; py < s; py++)
      for (let px = 0; px < s; px++) {
        const u = -2.1 + (px / s) * 2.7,
          v = -1.35 + (py / s) * 2.7;
        let x = 0,
          y = 0,
          k = 0;
        while (k < 40 && x * x + y * y < 4) {
          const t = x * x - y * y + u;
          y = 2 * x * y + v;
          x = t;
          k++;
        }
        const i = (py * s + px) * 4,
          w = k >= 40 ? 0 : Math.min(255, k * 14);
        img.data[i] = w * 0.5;
        img.data[i + 1] = w * 0.7;
        img.data[i + 2] = w;
        img.data[i + 3] = 255;
      }
    c.putImageData(img, 0, 0);
  },
};

function arrow(c: CanvasRenderingContext2D, x0: number, y0: number, x1: number, y1: number) {
  const a = Math.atan2(y1 - y0, x1 - x0);
  c.beginPath();
  c.moveTo(x0, y0);
  c.lineTo(x1, y1);
  c.lineTo(x1 - 9 * Math.cos(a - 0.4), y1 - 9 * Math.sin(a - 0.4));
  c.moveTo(x1, y1);
  c.lineTo(x1 - 9 * Math.cos(a + 0.4), y1 - 9 * Math.sin(a + 0.4));
  c.stroke();
}
function poly(c: CanvasRenderingContext2D, p: number[][], close = true) {
  c.beginPath();
  c.moveTo(p[0][0], p[0][1]);
  for (const q of p.slice(1)) c.lineTo(q[0], q[1]);
  if (close) c.closePath();
}
function cube(c: CanvasRenderingContext2D, s: number, perspective: boolean) {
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

export function drawThumbnail(canvas: HTMLCanvasElement, id: string): void {
  const s = 96;
  const dpr = Math.max(1, Math.round(devicePixelRatio || 1));
  canvas.width = s * dpr;
  canvas.height = s * dpr;
  const c = canvas.getContext('2d')!;
  c.setTransform(dpr, 0, 0, dpr, 0, 0);
  c.fillStyle = '#0f141b';
  c.fillRect(0, 0, s, s);
  if (id === 'fractals') {
    c.setTransform(1, 0, 0, 1, 0, 0);
    pictures.fractals(c, s * dpr);
    return;
  }
  pictures[id]?.(c, s);
}
