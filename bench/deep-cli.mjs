// Runs a CLI build from a directory of its own (node bench/deep-cli.mjs DIR fractal …): the deep
// bench builds the CLI there at its start, so that files edited in the tree during a run cannot
// send `icg` back to tsx (bin/icg.js runs dist-cli only while every input is unchanged). Loaded
// as bin/icg.js loads it, with V8's code cache.
import { readFileSync } from 'node:fs';
import { Script } from 'node:vm';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';

const [dir, ...args] = process.argv.slice(2);
const file = join(dir, 'icg.cjs');
let cachedData;
try {
  cachedData = readFileSync(join(dir, 'icg.cache'));
} catch {
  cachedData = undefined;
}
const code = `(function (exports, require, module, __filename, __dirname) {${readFileSync(file, 'utf8')}\n})`;
const script = new Script(code, { filename: file, cachedData });
const mod = { exports: {} };
script
  .runInThisContext()
  .call(mod.exports, mod.exports, createRequire(new URL('../package.json', import.meta.url)), mod, file, dirname(file));
process.exitCode = await mod.exports.main(args);
