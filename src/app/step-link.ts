// A step-through's position in the page's link, as #/polygon keeps its scanline: one
// whole-number parameter whose default, -1, means "not walking", so that a shared link reopens the
// walk at its step and a link without it opens the page not walking. The link is written through the
// kit; a step Play takes is a live change (kit.changed({ live: true }): saved at most every
// LIVE_SAVE_MS, Chromium allows 200 history replacements in 10 s), a step taken by hand a plain one.

export interface StepLinkKit<K extends string> {
  readonly p: { [k in K]: number };
  readonly signal: AbortSignal;
  changed(options?: { redraw?: boolean; live?: boolean }): void;
  onLink(fn: () => void): void;
}

export interface StepLink {
  /** The walk is at step i (-1: not walking): the parameter says so and the link follows. Call it from the source's show(i). */
  moved(i: number): void;
  /** The step the link asks for, once: at the start and after each link change (Back / Forward, a pasted link); else null. */
  take(): number | null;
}

/** Keeps the walk's step in `kit.p[key]`; `playing` says whether the walk's Play runs (its steps are then live changes). */
export function stepLink<K extends string>(kit: StepLinkKit<K>, key: K, playing: () => boolean): StepLink {
  let wanted: number | null = kit.p[key];
  kit.onLink(() => (wanted = kit.p[key]));
  return {
    moved(i) {
      if (kit.p[key] === i || kit.signal.aborted) return;
      kit.p[key] = i;
      kit.changed({ redraw: false, live: playing() }); // the walk draws itself
    },
    take() {
      const w = wanted;
      wanted = null;
      return w;
    },
  };
}
