// The Java 17 harness (standard library only): `javac Name.java`, then `java Name` speaks the line
// protocol of ./protocol.ts with the student's static method between the markers, in one public
// class named after the file. The harness's own code lives in a nested class of its own, so the
// student's helper methods never meet its names.
import type { CheckSpec, FunctionName } from '../types.ts';
import { BEGINS, ENDS, className, headLines, starterComment, type HarnessGenerator } from './common.ts';
import type { AnswerKind, FunctionProtocol, ParamKind } from './protocol.ts';
import { OUTPUT_LIMIT } from '../sandbox-program.ts';

/** The starter's body: compiles and does nothing useful yet, but returns the right type. */
const STUBS: Record<FunctionName, string> = {
  solve: 'return new double[] {0, 0, 0};',
  barycentric: 'return new double[] {0, 0, 0};',
  line: 'setPixel(x1, y1);',
  edges: 'return new double[0][];',
  insidePolygon: 'return false;',
  fillPolygon: '// call setPixel(x, y) for every pixel of the polygon',
  planes: 'return new double[0][];',
  insideBody: 'return false;',
  viewMatrix: 'return new double[][] {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};',
  project: 'return new double[] {0, 0};',
  bezier: 'return points[0];',
  backFacing: 'return false;',
  intensity: 'return 0;',
  escape: 'return 0;',
};

/** Each parameter's Java type. */
const TYPE: Record<ParamKind, string> = {
  int: 'int',
  double: 'double',
  vec2: 'double[]',
  vec3: 'double[]',
  mat3: 'double[][]',
  points2: 'double[][]',
  ipoints2: 'int[][]',
  points3: 'double[][]',
  faces: 'int[][]',
};

/** The return type of each kind of answer. */
const RETURNS: Record<AnswerKind, string> = {
  pixels: 'void',
  bool: 'boolean',
  int: 'int',
  number: 'double',
  vec: 'double[]',
  rows: 'double[][]',
};

/** How the harness reads one parameter from its token reader `tokens`. */
const READ: Record<ParamKind, string> = {
  int: 'tokens.integer()',
  double: 'tokens.number()',
  vec2: 'tokens.vec(2)',
  vec3: 'tokens.vec(3)',
  mat3: 'new double[][] {tokens.vec(3), tokens.vec(3), tokens.vec(3)}',
  points2: 'tokens.list(2)',
  ipoints2: 'tokens.intList(2)',
  points3: 'tokens.list(3)',
  faces: 'tokens.intList(3)',
};

/** How the harness writes the answer `v` of each kind. */
const WRITE: Record<AnswerKind, string> = {
  pixels: '',
  bool: 'out.write(v ? "true\\n" : "false\\n");',
  int: 'out.write(Integer.toString(v) + "\\n");',
  number: 'out.write(num(v) + "\\n");',
  vec: 'row(v);',
  rows: 'rows(v);',
};

/**
 * The file stays ASCII: JDK 17's javac reads a source in the locale's charset, and under LANG=C
 * a single "·" in a comment is a compile error.
 */
const ASCII: Record<string, string> = { '·': '*', '→': '->', '…': '...', '–': '-', '−': '-', '×': 'x', '°': ' degrees' };
const ascii = (line: string) => line.replace(/[^\x20-\x7e]/g, (c) => ASCII[c] ?? '?').replace(/\bline\((.*), setPixel\)/, 'line($1)');

function generate(spec: CheckSpec, proto: FunctionProtocol): string {
  const name = spec.name;
  const cls = className(name);
  const params = proto.params.map((q) => `${TYPE[q.kind]} ${q.name}`).join(', ');
  const comment = starterComment(spec).map((l) => `    // ${ascii(l)}`.trimEnd());
  // the arguments first (in their order), so that a bad case line is told before the call
  const reads = proto.params.map((q) => `${TYPE[q.kind]} ${q.name} = ${READ[q.kind]};`);
  const call = `${cls}.${name}(${proto.params.map((q) => q.name).join(', ')})`;
  const answer = [
    ...reads,
    'tokens.done();',
    proto.answer === 'pixels' ? `${call};` : `${RETURNS[proto.answer]} v = ${call};`,
    ...(proto.answer === 'pixels' ? [] : [WRITE[proto.answer]]),
  ].join('\n                ');
  const setPixel =
    proto.answer === 'pixels'
      ? `    /** Colours the pixel (x, y): the harness writes it as one line of the answer. */
    static void setPixel(int x, int y) {
        Harness.pixel(x, y);
    }

`
      : '';
  return `${headLines(java, name)
    .map((l) => `// ${l}`)
    .join('\n')}
//
// icg check ${name} --exec "${java.run(name)}" holds ${name} against ours (see "icg harness --help").
// Write ${name} between the two marker lines; everything else is the harness. What you print
// with System.out goes to stderr: standard output carries the answers.
import java.io.*;
import java.util.*;

public class ${cls} {
${setPixel}    // ---- ${BEGINS} ----
${comment.join('\n')}
    static ${RETURNS[proto.answer]} ${name}(${params}) {
        ${STUBS[name]}
    }
    // ---- ${ENDS} ----

    public static void main(String[] args) throws IOException {
        Harness.main();
    }

    /** The harness: reads each case, calls ${name}, writes its answer and \`end\`. */
    private static final class Harness {
${HARNESS_IO}${tokensClass(name)}${PRINTERS}        /** " (line N)" of the innermost frame of the student's code, or "". */
        private static String where(Throwable e) {
            for (StackTraceElement f : e.getStackTrace())
                if ("${cls}.java".equals(f.getFileName()) && !f.getClassName().startsWith("${cls}$Harness")
                        && f.getLineNumber() > 0)
                    return " (line " + f.getLineNumber() + ")";
            return "";
        }

        private static void answer(String text) throws IOException {
            calls = 0;
            try {
                Tokens tokens = new Tokens(text.trim().split("\\\\s+"));
                if (!tokens.s[0].equals("${name}"))
                    throw new IllegalArgumentException("this program checks ${name}, not " + text.substring(0, Math.min(40, text.length())));
                ${answer}
            } catch (Overflow e) {
                out.write("overflow\\n");
            } catch (Throwable e) { // StackOverflowError and OutOfMemoryError too
                String m = e.getMessage();
                String message = e.getClass().getSimpleName() + (m == null ? "" : ": " + m);
                out.write("error " + message.replaceAll("[\\\\r\\\\n]+", " ") + where(e) + "\\n");
            }
            out.write("end\\n");
            out.flush();
        }

        static void main() throws IOException {
            System.setOut(System.err);
            BufferedReader in = new BufferedReader(new InputStreamReader(System.in), 1 << 16);
            out.write("ready\\n");
            out.flush();
            for (String text; (text = in.readLine()) != null; ) answer(text);
        }
    }
}
`;
}

/** The harness's output: the buffered standard output, setPixel's cap and its Overflow, a pixel's line. */
const HARNESS_IO = `        private static final Writer out =
                new BufferedWriter(new OutputStreamWriter(new FileOutputStream(FileDescriptor.out)), 1 << 16);
        private static final int CAP = ${OUTPUT_LIMIT};
        private static int calls = 0;

        /** Thrown by setPixel past the cap; the answer is then \`overflow\`. */
        private static final class Overflow extends Error {
            Overflow() {
                super("called setPixel more than " + CAP + " times", null, false, false);
            }
        }

        static void pixel(int x, int y) {
            if (++calls > CAP) throw new Overflow();
            try {
                out.write(x + " " + y + "\\n");
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }

`;

/** The Tokens class: a case line's numbers read in turn (`name` for the message of a line too long). */
function tokensClass(name: string): string {
  return `        /** A case line's tokens, read in turn. */
        private static final class Tokens {
            private final String[] s;
            private int i = 1;

            Tokens(String[] s) {
                this.s = s;
            }

            String next() {
                if (i >= s.length) throw new IllegalArgumentException("the case line ended too soon");
                return s[i++];
            }

            void done() {
                if (i < s.length) throw new IllegalArgumentException("the case line has more numbers than ${name} takes");
            }

            double number() {
                String w = next();
                switch (w.toLowerCase(Locale.ROOT)) {
                    case "nan": return Double.NaN;
                    case "inf": case "infinity": return Double.POSITIVE_INFINITY;
                    case "-inf": case "-infinity": return Double.NEGATIVE_INFINITY;
                    default: return Double.parseDouble(w);
                }
            }

            int integer() {
                double d = number();
                if (d != Math.rint(d) || Math.abs(d) > Integer.MAX_VALUE)
                    throw new IllegalArgumentException("not an int: " + d);
                return (int) d;
            }

            double[] vec(int n) {
                double[] v = new double[n];
                for (int k = 0; k < n; k++) v[k] = number();
                return v;
            }

            double[][] list(int n) {
                double[][] v = new double[integer()][];
                for (int k = 0; k < v.length; k++) v[k] = vec(n);
                return v;
            }

            int[][] intList(int n) {
                int[][] v = new int[integer()][n];
                for (int k = 0; k < v.length; k++)
                    for (int j = 0; j < n; j++) v[k][j] = integer();
                return v;
            }
        }

`;
}

/** The answer's printers: a number, a row of numbers (or null), rows. */
const PRINTERS = `        private static String num(double v) {
            return Double.toString(v); // reads back to the same double (NaN, Infinity as they are)
        }

        private static void row(double[] v) throws IOException {
            if (v == null) {
                out.write("null\\n");
                return;
            }
            StringBuilder b = new StringBuilder();
            for (int k = 0; k < v.length; k++) b.append(k == 0 ? "" : " ").append(num(v[k]));
            out.write(b.append('\\n').toString());
        }

        private static void rows(double[][] v) throws IOException {
            if (v == null) out.write("null\\n");
            else for (double[] r : v) row(r);
        }

`;

export const java: HarnessGenerator = {
  lang: 'java',
  file: (name) => `${className(name)}.java`,
  build: (name) => `javac ${className(name)}.java`,
  run: (name) => `java ${className(name)}`,
  generate,
};
