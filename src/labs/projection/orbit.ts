// Orbiting the eye around the gaze: dragging turns it (azimuth about the z axis, elevation
// clamped short of straight up/down), the wheel scales its distance. Pointer capture, and
// pointercancel ends a drag like pointerup.
import { orbitEye } from '../../view/orbit.ts';

type V3 = [number, number, number] | number[];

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
