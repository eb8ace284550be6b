// What a lab page module exports and what the app shell gives it.
import type { PageModule } from '../app/types.ts';
import type { LabHelp, LabKeys } from '../ui/help-panel.ts';
import type { Thumbnail } from '../ui/thumbnail.ts';
export type { PageContext, PageModule } from '../app/types.ts';

/** A lab's facts, in its labs/<id>/lab.ts: the manifest, the home page and the help panel read them. */
export interface LabEntry {
  /** Route name: #/<id>. */
  id: string;
  /** The assignment's number, 1–8. */
  lab: number;
  title: string;
  summary: string;
  /** The "About this lab" panel: what is asked, the formulas, what to try, the controls. */
  help: LabHelp;
  /** The keyboard, listed once (the help panel shows it). */
  keys: LabKeys;
  /** The home page card's picture. */
  thumbnail: Thumbnail;
  /** Lazily loaded page. */
  load: () => Promise<PageModule>;
}
