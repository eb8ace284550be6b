// icg check NAME --exec "node NAME.js" on the JavaScript harness of each of the 14 functions
// (harness-interpreted.ts); skipped, saying so, when node is not on the machine.
import { JAVASCRIPT } from './harness-solutions.ts';
import { describeInterpretedHarness } from './harness-interpreted.ts';

describeInterpretedHarness('JavaScript', 'js', 'node', JAVASCRIPT);
