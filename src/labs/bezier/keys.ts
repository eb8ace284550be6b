// The keys of the bezier editor views (pure, tested): what a key does given the selection.
export type EditorAction = { kind: 'select'; index: number | null } | { kind: 'add' } | { kind: 'play' } | { kind: 't'; t: number };

/** [ / ] previous / next point (wrapping; from none: the last / the first), Escape none, Enter / Insert / A add, Space play, Home / End t. */
export function editorKey(key: string, selected: number | null, count: number): EditorAction | null {
  switch (key) {
    case ']':
      if (count === 0) return null;
      return { kind: 'select', index: selected === null ? 0 : (selected + 1) % count };
    case '[':
      if (count === 0) return null;
      return { kind: 'select', index: selected === null ? count - 1 : (selected - 1 + count) % count };
    case 'Escape':
      return selected === null ? null : { kind: 'select', index: null };
    case 'Enter':
    case 'Insert':
    case 'a':
    case 'A':
      return { kind: 'add' };
    case ' ':
      return { kind: 'play' };
    case 'Home':
      return { kind: 't', t: 0 };
    case 'End':
      return { kind: 't', t: 1 };
    default:
      return null;
  }
}

/** The point moved by (du, dv) along the view's two axes, rounded to 0.01. */
export function nudge(pt: readonly number[], axes: readonly [number, number], du: number, dv: number): number[] {
  const q = [pt[0], pt[1], pt[2]];
  q[axes[0]] = Math.round((q[axes[0]] + du) * 100) / 100;
  q[axes[1]] = Math.round((q[axes[1]] + dv) * 100) / 100;
  return q;
}
