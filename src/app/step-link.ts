// A step-through's position in the page's link, as #/polygon keeps its scanline: one
// whole-number parameter whose default, -1, means "not walking", so that a shared link reopens the
// walk at its step and a link without it opens the page not walking. The link is written through the
// kit; a step Play takes is a live change (kit.changed({ live: true }): saved at most every
// LIVE_SAVE_MS, Chromium allows 200 history replacements in 10 s), a step taken by hand a plain one.

export interface StepLinkKit<K extends string> {
  readonly p: { [k in K]: number };
  readonly signal: AbortSignal;
  changed(options?: { redraw?: boolean }): void;
  onLink(fn: () => void): void;
}

export interface StepLink {
  /** The walk is at step i (-1: not walking): the parameter says so and the link follows. Call it from the source's show(i). */
  moved(i: number): void;
  /** The step the link asks for, once: at the start and after each link change (Back / Forward, a pasted link); else null. */
  take(): number | null;
}

/** Keeps the walk's step in `kit.p[key]`; `playing` says whether the walk's Play runs (the link is then written less often). */
export function stepLink<K extends string>(kit: StepLinkKit<K>, key: K, playing: () => boolean): StepLink {
  let wanted: number | null = kit.p[key];
  let last = -Infinity;
  let timer: ReturnType<typeof setTimeout> | undefined;
  const save = () => {
    timer = undefined;
    last = performance.now();
    if (!kit.signal.aborted) kit.changed({ redraw: false }); // the walk draws itself
  };
  kit.onLink(() => (wanted = kit.p[key]));
  kit.signal.addEventListener('abort', () => clearTimeout(timer));
  return {
    moved(i) {
      if (kit.p[key] === i) return;
      kit.p[key] = i;
      const since = performance.now() - last;
      if (!playing() || since >= PLAY_SAVE_MS) {
        clearTimeout(timer);
        save();
      } else timer ??= setTimeout(save, PLAY_SAVE_MS - since); // the latest step, when it fires
    },
    take() {
      const w = wanted;
      wanted = null;
      return w;
    },
  };
}
