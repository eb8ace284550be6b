// What a lab page gives the "Your code" panel (src/app/your-code/panel.ts) for each checked
// function: its check, the page's current input as a case, and how to put a case on the page.
import type { CheckSpec, Json, Outcome } from '../../check/types.ts';

export interface CodeHooks<I extends Json[] = Json[]> {
  spec: CheckSpec<I>;
  /** The page's current input as a case of this function (Run and paste mode use it), or a sentence why there is none. */
  current(): I | string;
  /** Puts a case on the page ("Show this case"): writes the page's parameters (kit.p, then kit.refresh() and kit.changed()). */
  show(input: I): void;
  /**
   * Paste mode, for students who write the lab in C++, Python or Java: what to paste (one sentence)
   * and how to read it into the outcome the check judges. Absent: the function has no paste mode.
   */
  paste?: {
    hint: string;
    parse(text: string): Outcome | { error: string };
    /** What the output is compared with, when not this function's check on current(): lab 6 compares the whole curve. */
    against?: { spec: CheckSpec; current(): Json[] | string };
  };
}

/** What the panel needs of the page kit (src/app/page-kit.ts). */
export interface PanelKit {
  /** The page's 'code' slot: where the panel goes. */
  slot(name: 'code'): HTMLElement;
  readonly signal: AbortSignal;
  notice(key: string, text: string | null, kind?: 'info' | 'warn' | 'error'): void;
}
