// What a command writes. Commands print through this, so tests can capture stdout and stderr.
export interface Io {
  out(text: string): void;
  err(text: string): void;
  writeFile(path: string, data: Uint8Array): Promise<void>;
  readFile(path: string): Promise<Uint8Array>;
}
