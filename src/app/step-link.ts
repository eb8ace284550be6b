// A step-through's position in the page's link (issue 15), as #/polygon keeps its scanline: one
// whole-number parameter whose default, -1, means "not walking", so that a shared link reopens the
// walk at its step and an old link without it opens as before. The link is written through the
// kit (kit.changed, which saves once per frame); while Play runs it is written at most every
// PLAY_SAVE_MS and once more after the last step, so a walk at 30 steps per second does not write
// the hash 30 times a second (Chromium allows 200 history replacements in 10 s).

/** While playing, the link follows the walk at most this often (ms); a step within it is saved at its end. */
export const PLAY_SAVE_MS = 500;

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
