// Colours packed as 32-bit RGBA in the byte order of ImageData on little-endian machines (0xAABBGGRR).
export function rgba(r: number, g: number, b: number, a = 255): number {
  return (((a & 255) << 24) | ((b & 255) << 16) | ((g & 255) << 8) | (r & 255)) >>> 0;
}
export function red(c: number): number {
  return c & 255;
}
export function green(c: number): number {
  return (c >>> 8) & 255;
}
export function blue(c: number): number {
  return (c >>> 16) & 255;
}
export function alpha(c: number): number {
  return c >>> 24;
}
/** "#rrggbb" → packed colour; null when the text is not such a colour. */
export function parseHexColor(text: string): number | null {
  const m = /^#?([0-9a-f]{6})$/i.exec(text.trim());
  if (!m) return null;
  const v = parseInt(m[1], 16);
  return rgba((v >> 16) & 255, (v >> 8) & 255, v & 255);
}
export function toHexColor(c: number): string {
  const h = (x: number) => x.toString(16).padStart(2, '0');
  return `#${h(red(c))}${h(green(c))}${h(blue(c))}`;
}
export const BLACK = rgba(0, 0, 0);
export const WHITE = rgba(255, 255, 255);
