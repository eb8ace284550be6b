// icg check NAME --exec "python3 NAME.py" on the Python harness of each of the 14 functions
// (harness-interpreted.ts); skipped, saying so, when python3 is not on the machine.
import { PYTHON } from './harness-solutions.ts';
import { describeInterpretedHarness } from './harness-interpreted.ts';

describeInterpretedHarness('Python', 'python', 'python3', PYTHON);
