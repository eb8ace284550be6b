// The page kit: what every lab page needs from the shell, written once. A page declares its
// parameter schema and a mount function; the kit reads the parameters from the link (bad values
// fall back with a notice), binds controls to them, saves after a change (at the next animation
// frame or after SAVE_AFTER_MS, whichever comes first: a hidden tab runs no frames; a live change,
// a drag or Play, at most every LIVE_SAVE_MS) and redraws on the next animation frame, and takes
// link changes (Back/Forward to the app's own entries) for every page, focused fields included.
import type { PageContext, PageModule } from './types.ts';
import { readParams, writeParams, type Schema, type Values } from '../formats/params.ts';
import {
  bindCheck,
  bindNumber,
  bindNumberAt,
  bindSelect,
  bindVector,
  type Binding,
  type VectorField,
  type VectorFieldOptions,
} from '../ui/widgets.ts';
import { h, type NumberFieldOptions } from '../ui/dom.ts';
import { download } from '../ui/download.ts';

type Kind = 'info' | 'warn' | 'error';

/** The named places of a page: the page puts each where its layout wants it, its parts fill them. */
export type SlotName = 'controls' | 'views' | 'readouts' | 'walk' | 'code';
const SLOTS: readonly SlotName[] = ['controls', 'views', 'readouts', 'walk', 'code'];

/**
 * A change is saved at the next animation frame, or after this long if no frame came first (a
 * hidden or background tab runs no animation frames). The time counts from the first unsaved
 * change, so a stream of changes is still saved at least this often.
 */
export const SAVE_AFTER_MS = 150;
/**
 * A live change (a drag, Play) is drawn at the next frame but saved at most this often, and once
 * when a plain change ends it: Chromium drops history writes past 200 in 10 s, which a drag saving
 * every frame passes within a few seconds.
 */
export const LIVE_SAVE_MS = 300;

export interface Kit<S extends Schema> extends Binding<Values<S>> {
  /** The page's parameters: one plain object, what the link stores and the controls edit. */
  readonly p: Values<S>;
  readonly root: HTMLElement;
  /**
   * A named place on the page (a box without a layout of its own: display contents). The page puts
   * it where it wants it; a part (a walk, Your code) appends to it instead of looking for its
   * neighbours. A slot the page did not place is put at the end of the page, in SLOTS order.
   */
  slot(name: SlotName): HTMLElement;
  readonly signal: AbortSignal;
  onCleanup(fn: () => void): void;
  /**
   * The parameters changed: save them (once, at the next frame or after SAVE_AFTER_MS) and redraw.
   * `push` adds a history entry. `live`: a drag or Play still going on: redrawn every frame, saved
   * at most every LIVE_SAVE_MS, never pushed; its end calls changed() without live, which saves at once.
   */
  changed(options?: { push?: boolean; redraw?: boolean; live?: boolean }): void;
  /** The page's drawing, called at most once per animation frame after a change. */
  draw(fn: () => void): void;
  /** Schedules a redraw without saving (a hover, an animation step). */
  redraw(): void;
  /** Called after the parameters were replaced from outside, before the redraw. */
  onLink(fn: () => void): void;
  /** Shows every bound control's parameter again (`force`: also in a focused control). */
  refresh(force?: boolean): void;
  /** One notice per cause: a new text replaces the key's notice, null removes it. */
  notice(key: string, text: string | null, kind?: Kind): void;
  /** The same notices (one per cause) inside `box`, next to the controls they are about. */
  noticesIn(box: HTMLElement): (key: string, text: string | null, kind?: Kind) => void;
  /** Says what a key or a drag on a canvas did, in the page's one polite live region (id page-said). */
  say(text: string): void;
  /** Saves `data` as the downloaded file `name` (text as UTF-8 of `type`, text/plain by default). */
  download(name: string, data: Blob | string, type?: string): void;
  number(key: Extract<NumberKeys<S>, string>, label: string, opts?: NumberFieldOptions): ReturnType<typeof bindNumber>;
  select(
    key: Extract<StringKeys<S>, string>,
    label: string,
    options: readonly (string | readonly [string, string])[],
    attrs?: { id?: string },
  ): ReturnType<typeof bindSelect>;
  /** A number field bound to entry `index` of a list parameter. */
  numberAt(key: Extract<keyof S, string>, index: number, label: string, opts?: NumberFieldOptions): ReturnType<typeof bindNumberAt>;
  check(key: Extract<BoolKeys<S>, string>, label: string, attrs?: { id?: string }): ReturnType<typeof bindCheck>;
  /** Three fields x, y, z bound to a list parameter (an eye, a gaze, a light). */
  vector(key: Extract<keyof S, string>, opts: VectorFieldOptions): VectorField;
}
type NumberKeys<S extends Schema> = { [K in keyof S]: S[K] extends { type: 'number' } ? K : never }[keyof S];
type StringKeys<S extends Schema> = { [K in keyof S]: S[K] extends { type: 'enum' } | { type: 'string' } ? K : never }[keyof S];
type BoolKeys<S extends Schema> = { [K in keyof S]: S[K] extends { type: 'bool' } ? K : never }[keyof S];

/** One notice per key: `show` puts a notice up and returns how to take it down. */
function keyedNotices(show: (text: string, kind: Kind) => () => void) {
  const shown = new Map<string, () => void>();
  const notice = (key: string, text: string | null, kind: Kind = 'warn') => {
    shown.get(key)?.();
    shown.delete(key);
    if (text !== null) shown.set(key, show(text, kind));
  };
  return Object.assign(notice, { keys: () => [...shown.keys()] });
}

export interface DefinedPage<S extends Schema> extends PageModule {
  schema: S;
}

/** A lab page: its schema and what it builds. The kit does the parameters, saving, redraws and links. */
export function definePage<S extends Schema>(schema: S, build: (kit: Kit<S>) => void | Promise<void>): DefinedPage<S> {
  return { schema, mount: (root, ctx) => mountPage(schema, build, root, ctx) };
}

async function mountPage<S extends Schema>(
  schema: S,
  build: (kit: Kit<S>) => void | Promise<void>,
  root: HTMLElement,
  ctx: PageContext,
): Promise<void> {
  const p = readParams(schema, ctx.query).values;
  const refreshers: ((force: boolean) => void)[] = [];
  const drawers: (() => void)[] = [];
  const linkHooks: (() => void)[] = [];
  const frame = pageFrame(root, ctx.header);
  const saves = saving(
    ctx,
    () => writeParams(schema, p),
    () => drawers.forEach((fn) => fn()),
  );

  const notice = keyedNotices(ctx.notice);
  let badLink = false; // the link just read had a bad value: it is rewritten with what was used instead
  /** The link's bad values, one notice each; they go away when a later link is read cleanly. */
  const linkProblems = (q: URLSearchParams) => {
    const { values, problems } = readParams(schema, q);
    for (const k of notice.keys()) if (k.startsWith('link:')) notice(k, null);
    problems.forEach((pr, i) => notice(`link:${i}`, `The link has a bad parameter: ${pr}.`));
    badLink = problems.length > 0;
    return values;
  };
  linkProblems(ctx.query);

  const kit: Kit<S> = {
    p,
    root,
    slot: frame.slot,
    signal: ctx.signal,
    onCleanup: (fn) => ctx.onCleanup(fn),
    changed: saves.changed,
    draw: (fn) => drawers.push(fn),
    redraw: () => saves.schedule(true),
    onLink: (fn) => linkHooks.push(fn),
    refresh: (force = false) => refreshers.forEach((fn) => fn(force)),
    onRefresh: (fn) => refreshers.push(fn),
    notice,
    noticesIn: (box) =>
      keyedNotices((text, kind) => {
        const el = box.appendChild(h('div', { class: `notice ${kind}`, text }));
        return () => el.remove();
      }),
    download,
    say: frame.say,
    number: (key, label, opts) => bindNumber(kit, key as never, label, opts),
    select: (key, label, options, attrs) => bindSelect(kit, key as never, label, options, attrs),
    numberAt: (key, index, label, opts) => bindNumberAt(kit, key as never, index, label, opts),
    check: (key, label, attrs) => bindCheck(kit, key as never, label, attrs),
    vector: (key, opts) => bindVector(kit, key as never, opts),
  };
  ctx.onQueryChange((q) => {
    Object.assign(p, linkProblems(q));
    kit.refresh(true);
    for (const fn of linkHooks) fn();
    saves.schedule(true);
    if (badLink) kit.changed({ redraw: false });
  });

  await build(kit);
  frame.placeSlots();
  if (!ctx.signal.aborted) for (const fn of drawers) fn(); // the first picture at once
  if (badLink && !ctx.signal.aborted) kit.changed({ redraw: false }); // the link shows the values in use, not the refused ones
}

/** A lab page's frame: its heading, its lead, the one polite live region of what the canvas did, and the slots. */
function pageFrame(root: HTMLElement, header: PageContext['header']) {
  const slots = new Map<SlotName, HTMLElement>();
  let said: HTMLElement | null = null;
  if (header) {
    said = h('p', { class: 'visually-hidden', role: 'status', 'aria-live': 'polite', id: 'page-said' });
    root.append(h('h1', { text: header.heading }), h('p', { class: 'lead', text: header.lead }), said);
  }
  return {
    slot(name: SlotName): HTMLElement {
      let el = slots.get(name);
      if (!el) slots.set(name, (el = h('div', { class: `slot slot-${name}`, style: 'display:contents' })));
      return el;
    },
    say: (text: string) => void (said && (said.textContent = text)),
    /** The slots the page did not place go at its end. */
    placeSlots() {
      for (const name of SLOTS) {
        const el = slots.get(name);
        if (el && !el.parentNode) root.append(el);
      }
    },
  };
}

/**
 * The save rate: a change is saved at the next animation frame or after SAVE_AFTER_MS (a live one
 * after LIVE_SAVE_MS, not at the frame), once for all changes before it; the frame also draws.
 */
function saving(ctx: PageContext, query: () => URLSearchParams, draw: () => void) {
  let raf = 0,
    saveTimer: ReturnType<typeof setTimeout> | undefined,
    dirty = false,
    eager = false, // an unsaved change that was not live: the next frame saves
    push = false,
    wantDraw = false;
  /** Saves the parameters once for everything changed since the last save; the other way of saving is called off. */
  const save = () => {
    dirty = eager = false;
    if (saveTimer !== undefined) clearTimeout(saveTimer);
    saveTimer = undefined;
    ctx.setQuery(query(), { push });
    push = false;
  };
  const frame = () => {
    raf = 0;
    if (ctx.signal.aborted) return;
    if (dirty && eager) save();
    if (!wantDraw) return;
    wantDraw = false;
    draw();
  };
  /** The timer came before a frame: save now; the frame is still wanted only for a drawing. */
  const saveLate = () => {
    saveTimer = undefined;
    if (ctx.signal.aborted || !dirty) return;
    save();
    if (raf && !wantDraw) {
      cancelAnimationFrame(raf);
      raf = 0;
    }
  };
  /** One animation frame does the saving and, when asked, the drawing of everything changed before it. */
  const schedule = (wanted: boolean) => {
    wantDraw ||= wanted;
    if (!raf && !ctx.signal.aborted) raf = requestAnimationFrame(frame);
  };
  ctx.onCleanup(() => {
    if (raf) cancelAnimationFrame(raf);
    raf = 0;
    if (saveTimer !== undefined) clearTimeout(saveTimer);
    saveTimer = undefined;
    if (dirty) save(); // a change made just before leaving is kept
  });
  const changed = (options?: { push?: boolean; redraw?: boolean; live?: boolean }) => {
    const live = !!options?.live;
    dirty = true;
    eager ||= !live;
    push ||= !live && !!options?.push;
    if (saveTimer === undefined && !ctx.signal.aborted) saveTimer = setTimeout(saveLate, live ? LIVE_SAVE_MS : SAVE_AFTER_MS);
    schedule(options?.redraw !== false);
  };
  return { changed, schedule };
}
