// The panel's keyboard: Ctrl+Enter (⌘+Enter on a Mac) runs the code, from the editor (before
// CodeMirror's own Mod-Enter, which would insert a line) or anywhere else in the panel.
export function runOnModEnter(panel: HTMLElement, run: () => void): void {
  panel.addEventListener(
    'keydown',
    (e) => {
      if (e.key !== 'Enter' || !(e.ctrlKey || e.metaKey) || e.altKey || e.shiftKey) return;
      if ((e.target as Element | null)?.closest?.('.yc-paste')) return; // the pasted output has its own button
      e.preventDefault();
      e.stopPropagation();
      run();
    },
    { capture: true },
  );
}
