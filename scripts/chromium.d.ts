export const chromiumArgs: string[];
export function chromiumPath(env?: Record<string, string | undefined>, exists?: (p: string) => boolean): string | null;
export interface BrowserDeps {
  env?: Record<string, string | undefined>;
  exists?: (p: string) => boolean;
  managedPath: () => string | null;
  install: () => boolean;
}
export function resolveBrowser(deps: BrowserDeps): { source: 'system' | 'managed' | 'installed'; path: string } | null;
