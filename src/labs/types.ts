// What a lab page module exports and what the app shell gives it.
import type { PageModule } from '../app/types.ts';
import type { LabHelp, LabKeys } from '../ui/help-panel.ts';
import type { Thumbnail } from '../ui/thumbnail.ts';
export type { PageContext } from '../app/types.ts';

/** A lab's words, kept as data in labs/<id>/about.json: title, card summary, help panel and keys. */
export type LabAbout = Pick<LabEntry, 'id' | 'lab' | 'title' | 'summary' | 'heading' | 'lead' | 'help' | 'keys'>;

/** A lab's facts, in its labs/<id>/lab.ts (the words from about.json beside it): the manifest, the home page and the help panel read them. */
export interface LabEntry {
  /** Route name: #/<id>. */
  id: string;
  /** The assignment's number, 1–8. */
  lab: number;
  title: string;
  summary: string;
  /** The page's own heading and the paragraph under it (the page kit shows them). */
  heading: string;
  lead: string;
  /** The "About this lab" panel: what is asked, the formulas, what to try, the controls. */
  help: LabHelp;
  /** The keyboard, listed once (the help panel shows it). */
  keys: LabKeys;
  /** The home page card's picture. */
  thumbnail: Thumbnail;
  /** Lazily loaded page. */
  load: () => Promise<PageModule>;
}

/** A lab's entry from its words (about.json, shape checked by tests/unit/labs/about.test.ts), thumbnail and loader. */
export function labEntry(about: unknown, thumbnail: Thumbnail, load: () => Promise<PageModule>): LabEntry {
  return { ...(about as LabAbout), thumbnail, load };
}
