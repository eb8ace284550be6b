// The one step-through control set every page uses to walk its procedure: Back, Step, Play/Pause
// with a speed (steps per second), a button that leaves the walk and shows the whole result, the
// position "step i of n", and a polite live region that reads each step's sentence. The keys work
// while the focus is in the control set, the same on every page:
//   → or .  step        ← or ,  back        Space  play / pause
//   Home    first step  End     last step   Escape the whole result (leave the walk)
// (on the speed slider the arrows, Home and End move the slider, as a slider's keys do).
// The page owns what a step is: `show(i)` puts step i on the page (i = -1: the whole result, no
// walk) and returns its sentence. Play runs on animation frames, pauses at the last step and
// stops when the page is left (the kit's signal).
import { h, button } from '../ui/dom.ts';
import './step-through.css';

export interface StepSource {
  /** The prefix of the controls' ids: `${id}-prev`, `${id}-next`, `${id}-play`, `${id}-speed`, `${id}-all`, `${id}-pos`, `${id}-live`. */
  id: string;
  /** The group's accessible name, e.g. "scanline walk". */
  label: string;
  /** The number of steps of the current input (0: nothing to walk). */
  count(): number;
  /** Puts step i on the page (-1: the whole result) and says it in one sentence. */
  show(i: number): { sentence: string };
  /** What the steps are called in the readout: "step" gives "step 3 of 12". */
  unit?: string;
  /** The text of the button that leaves the walk (default "all"). */
  allText?: string;
  /** The buttons' titles (tooltips), e.g. "next scanline (starts at y_min)". */
  titles?: { prev?: string; next?: string; all?: string };
  /** The readout while not walking (default "not stepping"). */
  idleText?: string;
  /** The speed at start, steps per second (default 4). */
  speed?: number;
  /** Nodes shown after the controls on the same line (the page's own line for the step). */
  extra?: Node[];
}

export interface StepThrough {
  readonly el: HTMLElement;
  /** The current step (-1: the whole result). */
  readonly index: number;
  readonly playing: boolean;
  /** Goes to step i (clamped; -1 leaves the walk), shows it and reads its sentence. */
  set(i: number): void;
  /**
   * The page moved to step i itself (its own keys, a link, a reload): the readout follows, show()
   * is not called. With `say`, a new step (not -1) is read in the live region: say() is its sentence.
   */
  sync(i: number, say?: () => string): void;
  /** The input changed: stop playing and leave the walk (show(-1) is called). */
  reset(): void;
  play(): void;
  pause(): void;
}

const SPEED_MIN = 1,
  SPEED_MAX = 30;

/**
 * The source of a walk whose "all" button leaves it for the whole result (the whole line, the
 * verdict, the whole frame): the button says `result`, the readout at rest "the <result>" and its
 * title "leave the walk: the <result>"; `src` may still set any of them.
 */
export function towardsResult(result: string, src: StepSource): StepSource {
  return { allText: result, idleText: `the ${result}`, ...src, titles: { all: `leave the walk: the ${result}`, ...src.titles } };
}

/** The control set for `src`; `kit` gives the page's signal (play stops when the page is left). */
export function stepThrough(kit: { signal: AbortSignal }, src: StepSource): StepThrough {
  const id = src.id;
  const unit = src.unit ?? 'step';
  let index = -1,
    speed = clampSpeed(src.speed ?? 4);
  const b = stepButtons(src, unit, {
    back: () => back(),
    step: () => step(),
    play: () => (loop.on ? pause() : play()),
    all: () => set(-1),
  });
  const { slider, label: speedLabel } = speedControl(id, unit, speed, (v) => (speed = v));
  const pos = h('span', { id: `${id}-pos`, class: 'mono step-pos', 'aria-live': 'off' });
  const live = h('span', { id: `${id}-live`, class: 'visually-hidden', role: 'status', 'aria-live': 'polite' });
  const el = stepGroup(src.label, [b.prev, b.next, b.play, speedLabel, b.all, ' ', pos, ' ', ...(src.extra ?? []), live]);
  const loop = playLoop(
    kit.signal,
    el,
    () => speed,
    () => step(),
  );
  const stopPlay = () => loop.stop();
  const readout = () => showReadout(b, pos, { src, unit, index, playing: loop.on });
  const go = (i: number, say: boolean) => {
    const n = src.count();
    index = n === 0 ? -1 : Math.max(-1, Math.min(n - 1, Math.round(i)));
    const { sentence } = src.show(index);
    if (say) live.textContent = sentence;
    if (loop.on && (index < 0 || index >= n - 1)) stopPlay(); // leaving the walk (Escape, the result) ends Play too
    readout();
  };
  const set = (i: number) => go(i, true);
  const step = () => set(index < 0 ? 0 : index + 1);
  const back = () => set(index < 0 ? 0 : index - 1 < 0 ? 0 : index - 1);
  const play = () => {
    const n = src.count();
    if (n === 0 || kit.signal.aborted) return;
    loop.on = true;
    if (index < 0 || index >= n - 1) set(0); // from the start (again)
    loop.start();
    readout();
  };
  const pause = () => {
    stopPlay();
    readout();
  };
  kit.signal.addEventListener('abort', stopPlay);

  listenStepKeys(el, slider, kit.signal, { step, back, play: () => b.play.click(), set, count: src.count });
  readout();

  return {
    el,
    get index() {
      return index;
    },
    get playing() {
      return loop.on;
    },
    set,
    sync(i: number, say?: () => string) {
      const n = src.count();
      const was = index;
      index = n === 0 ? -1 : Math.max(-1, Math.min(n - 1, i));
      if (loop.on && (index < 0 || index >= n - 1)) stopPlay();
      if (say && index >= 0 && index !== was) live.textContent = say();
      readout();
    },
    reset() {
      stopPlay();
      go(-1, false);
    },
    play,
    pause,
  };
}

/** The control set's group: its label, then the parts. */
function stepGroup(label: string, parts: (Node | string)[]): HTMLElement {
  const keys = `${label}: ← → or , . step, Space plays, Home / End, Escape shows all`;
  return h(
    'div',
    { class: 'step-through', role: 'group', 'aria-label': keys },
    h('span', { class: 'muted', text: `${label}: ` }),
    ...parts,
  );
}

/** Where the walk is ("step 3 of 9"), which buttons can act, and Play or Pause. */
function showReadout(
  b: Record<'prev' | 'next' | 'play', HTMLButtonElement>,
  pos: HTMLElement,
  at: { src: StepSource; unit: string; index: number; playing: boolean },
): void {
  const { src, unit, index, playing } = at;
  const n = src.count();
  pos.textContent = index < 0 ? (src.idleText ?? 'not stepping') : `${unit} ${index + 1} of ${n}`;
  // not disabled at the ends (a focused button that is disabled loses the keys); aria-disabled says it
  b.prev.disabled = b.next.disabled = b.play.disabled = n === 0;
  b.prev.setAttribute('aria-disabled', String(n > 0 && index === 0));
  b.next.setAttribute('aria-disabled', String(n > 0 && index >= n - 1));
  b.play.textContent = playing ? 'Pause' : 'Play';
  b.play.setAttribute('aria-pressed', String(playing));
}

/** Play's frame loop: one step every 1/speed s while `on`, until the page is left or `el` is removed. */
function playLoop(signal: AbortSignal, el: HTMLElement, speed: () => number, step: () => void) {
  let raf = 0,
    last = 0;
  const loop = {
    on: false,
    stop() {
      loop.on = false;
      if (raf) cancelAnimationFrame(raf);
      raf = 0;
    },
    start() {
      last = performance.now();
      if (!raf && loop.on) raf = requestAnimationFrame(tick);
    },
  };
  const tick = (t: number) => {
    raf = 0;
    if (!loop.on || signal.aborted || !el.isConnected) return loop.stop();
    if (t - last >= 1000 / speed()) {
      last = t;
      step();
      if (!loop.on) return;
    }
    raf = requestAnimationFrame(tick);
  };
  return loop;
}

/** ◀, ▶, Play and the button that leaves the walk. */
function stepButtons(
  src: StepSource,
  unit: string,
  on: { back(): void; step(): void; play(): void; all(): void },
): Record<'prev' | 'next' | 'play' | 'all', HTMLButtonElement> {
  const small = (text: string, suffix: string, title: string | undefined, fn: () => void) =>
    button(text, fn, { class: 'small', id: `${src.id}-${suffix}`, title });
  const prev = small('◀', 'prev', src.titles?.prev ?? `previous ${unit}`, on.back);
  const next = small('▶', 'next', src.titles?.next ?? `next ${unit}`, on.step);
  prev.setAttribute('aria-keyshortcuts', 'ArrowLeft');
  next.setAttribute('aria-keyshortcuts', 'ArrowRight');
  const play = small('Play', 'play', 'play / pause (Space)', on.play);
  play.setAttribute('aria-pressed', 'false');
  const all = small(src.allText ?? 'all', 'all', src.titles?.all, on.all);
  return { prev, next, play, all };
}

/** The speed slider (units per second) with its readout; `onSpeed` gets each new speed. */
function speedControl(
  id: string,
  unit: string,
  speed: number,
  onSpeed: (v: number) => void,
): { slider: HTMLInputElement; label: HTMLElement } {
  const slider = h('input', {
    type: 'range',
    id: `${id}-speed`,
    min: SPEED_MIN,
    max: SPEED_MAX,
    step: 1,
    value: String(speed),
    'aria-label': `speed, ${unit}s per second`,
    style: 'width:6em;vertical-align:middle',
  });
  const speedText = h('span', { class: 'muted mono step-speed', text: `${speed}/s` });
  slider.addEventListener('input', () => {
    const v = clampSpeed(Number(slider.value));
    onSpeed(v);
    speedText.textContent = `${v}/s`;
    slider.setAttribute('aria-valuetext', `${v} ${unit}s per second`);
  });
  return { slider, label: h('label', { class: 'step-speed-label muted' }, ' speed ', slider, speedText) };
}

/** The control set's keys: . and → step, , and ← back, Space plays, Home / End, Escape leaves the walk (the arrows move the slider on it). */
function listenStepKeys(
  el: HTMLElement,
  slider: HTMLInputElement,
  signal: AbortSignal,
  on: { step(): void; back(): void; play(): void; set(i: number): void; count(): number },
): void {
  el.addEventListener(
    'keydown',
    (e) => {
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      const onSlider = e.target === slider;
      let used = true;
      if (e.key === '.' || (e.key === 'ArrowRight' && !onSlider)) on.step();
      else if (e.key === ',' || (e.key === 'ArrowLeft' && !onSlider)) on.back();
      else if (e.key === ' ' && !onSlider) on.play();
      else if (e.key === 'Home' && !onSlider) on.set(0);
      else if (e.key === 'End' && !onSlider) on.set(on.count() - 1);
      else if (e.key === 'Escape') on.set(-1);
      else used = false;
      if (used) {
        e.preventDefault();
        e.stopPropagation();
      }
    },
    { signal },
  );
  // a button's own Space (a click on keyup) would act a second time
  el.addEventListener('keyup', (e) => e.key === ' ' && e.target !== slider && e.preventDefault(), { signal });
}

function clampSpeed(v: number): number {
  return Number.isFinite(v) ? Math.max(SPEED_MIN, Math.min(SPEED_MAX, Math.round(v))) : 4;
}
