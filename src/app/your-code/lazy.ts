// The parts of "Your code" a page needs only once the panel is opened: the editor (CodeMirror) and
// the check's runner (fast-check, for the generated cases and the shrinking). Each is a chunk of the
// build of its own (vite bundles them: nothing comes from elsewhere), fetched by import() the first
// time the panel opens, so a page whose panel stays closed never loads them.
import type { codeEditor } from '../../ui/code-editor.ts';
import type { judgeOutcome, runCheck } from '../../check/runner.ts';

export interface EditorPart {
  codeEditor: typeof codeEditor;
}
export interface RunnerPart {
  runCheck: typeof runCheck;
  judgeOutcome: typeof judgeOutcome;
}

/** One load at a time, kept once it succeeded; a failed load is tried again at the next call. */
function once<T>(load: () => Promise<T>): () => Promise<T> {
  let p: Promise<T> | null = null;
  return () => {
    if (!p) {
      const mine = load();
      p = mine;
      mine.catch(() => {
        if (p === mine) p = null;
      });
    }
    return p;
  };
}

export const loadEditor = once<EditorPart>(() => import('../../ui/code-editor.ts'));
export const loadRunner = once<RunnerPart>(() => import('../../check/runner.ts'));

/** What a failed load says on the panel: the reason, short, without the chunk's address. */
export function loadFailure(what: string, e: unknown): string {
  const why = e instanceof Error ? e.message : String(e);
  const short = why
    .replace(/\s*https?:\/\/\S+/g, '')
    .replace(/[:\s]+$/, '')
    .slice(0, 200);
  return `The ${what} could not be loaded${short ? ` (${short})` : ''}. Your code is kept in this browser; try again, or reload the page.`;
}
