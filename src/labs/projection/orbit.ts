// Orbiting the eye around the gaze: dragging turns it (azimuth about the z axis, elevation
// clamped short of straight up/down), the wheel scales its distance. Pointer capture, and
// pointercancel ends a drag like pointerup.
type V3 = [number, number, number] | number[];

const MAX_ELEVATION = (89 * Math.PI) / 180;

/** The eye after turning by dAz, dEl (radians) and scaling its distance by k, about the gaze. */
export function orbitEye(eye: readonly number[], gaze: readonly number[], dAz: number, dEl: number, k = 1): number[] {
  const d = [eye[0] - gaze[0], eye[1] - gaze[1], eye[2] - gaze[2]];
  const r = Math.hypot(d[0], d[1], d[2]);
  if (!(r > 0)) return [...eye];
  const az = Math.atan2(d[1], d[0]) + dAz;
  const el = Math.max(-MAX_ELEVATION, Math.min(MAX_ELEVATION, Math.asin(Math.max(-1, Math.min(1, d[2] / r))) + dEl));
  const r2 = Math.max(1e-3, r * k);
  const round = (x: number) => Number(x.toPrecision(10)); // short numbers in the fields and the link
  return [round(gaze[0] + r2 * Math.cos(el) * Math.cos(az)), round(gaze[1] + r2 * Math.cos(el) * Math.sin(az)), round(gaze[2] + r2 * Math.sin(el))];
}

export function attachOrbit(target: HTMLElement, get: () => { eye: V3; gaze: V3 }, set: (eye: number[]) => void, signal: AbortSignal): void {
  let drag: { id: number; x: number; y: number } | null = null;
  const opt = { signal };
  target.addEventListener('pointerdown', (e) => {
    if (e.button !== 0) return;
    drag = { id: e.pointerId, x: e.clientX, y: e.clientY };
    target.setPointerCapture(e.pointerId);
    e.preventDefault();
  }, opt);
  target.addEventListener('pointermove', (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag.x = e.clientX; drag.y = e.clientY;
    const { eye, gaze } = get();
    set(orbitEye(eye, gaze, -dx * 0.01, dy * 0.01));
  }, opt);
  const end = (e: PointerEvent) => { if (drag && e.pointerId === drag.id) drag = null; };
  target.addEventListener('pointerup', end, opt);
  target.addEventListener('pointercancel', end, opt);
  target.addEventListener('wheel', (e) => {
    e.preventDefault();
    const { eye, gaze } = get();
    set(orbitEye(eye, gaze, 0, 0, Math.exp(Math.max(-100, Math.min(100, e.deltaY)) * 0.002)));
  }, { signal, passive: false });
}
