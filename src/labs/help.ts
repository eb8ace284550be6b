// The "About this lab" panel of each page, in our own words: what the assignment asks, the
// formulas it uses (LaTeX, rendered by the bundled KaTeX), what to try, and the controls.
export interface LabHelp {
  asks: string;
  formulas: { tex: string; note: string }[];
  tryThis: string[];
  controls: string[];
}

export const help: Record<string, LabHelp> = {
  vectors: {
    asks: 'Compute with vectors and matrices (assignment 1.4.1), solve three linear equations (1.4.2) and find the barycentric coordinates of a point T in triangle ABC (1.4.3). Every result of 1.4.1 is computed twice: by our own math module and by gl-matrix.',
    formulas: [
      { tex: 'v_1 \\cdot v_2 = x_1x_2 + y_1y_2 + z_1z_2', note: 'dot product (1.2)' },
      { tex: 'v_1 \\times v_2 = (y_1z_2 - y_2z_1,\\; -x_1z_2 + x_2z_1,\\; x_1y_2 - x_2y_1)', note: 'cross product (1.6)' },
      {
        tex: '\\begin{bmatrix}t_1\\\\t_2\\\\t_3\\end{bmatrix} = \\begin{bmatrix}A_x & B_x & C_x\\\\A_y & B_y & C_y\\\\A_z & B_z & C_z\\end{bmatrix}^{-1}\\begin{bmatrix}T_x\\\\T_y\\\\T_z\\end{bmatrix},\\quad t_1+t_2+t_3=1',
        note: 'barycentric coordinates (1.3); a singular row is replaced by t1 + t2 + t3 = 1',
      },
    ],
    tryThis: [
      'Make B singular (two equal rows): M3 has no inverse and the page says so.',
      'Make the second equation a multiple of the first: no solution, or infinitely many.',
      'Put vertex A at the origin: the matrix is singular and the row-replacement fallback is used.',
    ],
    controls: [
      'Type in any field; a value that is not a number is marked red (the reason is in its tooltip) and ignored, the last valid value stays in use.',
      'Tab / Shift+Tab move through every field in reading order: a, b, c, then A and B row by row, the equations, the triangle; the focused field has a blue ring.',
      'Export state / Import state… (above the page) save and reload every operand as one JSON file.',
    ],
  },
  line: {
    asks: 'Draw the line from V1 to V2 with Bresenham’s procedure (integer arithmetic, every octant) and compare it with the line OpenGL draws between the same points, 20 pixels higher (assignment 2.5).',
    formulas: [
      { tex: 'y = ax + b, \\qquad a = \\frac{y_2-y_1}{x_2-x_1}', note: 'the line through V1 and V2 (2.2)' },
      {
        tex: 'd = 2\\,\\Delta y - \\Delta x,\\quad d \\mathrel{+}= 2\\,\\Delta y \\;(-\\,2\\,\\Delta x \\text{ when } y \\text{ steps})',
        note: 'Bresenham’s integer decision variable (2.7)',
      },
    ],
    tryThis: [
      'Switch to the floating-point version of 2.6.1 and draw a line steeper than 45°: it breaks.',
      'Zoom in and turn on the overlay: WebGL leaves out one end pixel.',
    ],
    controls: [
      'Mouse: press at V1, drag, release at V2; pressing on an end point drags just that end.',
      'Keyboard: Tab to the canvas (a blue ring shows the focus and an orange box the end point that moves); 1 / 2 pick V1 / V2, Space switches between them; ← → ↑ ↓ move it by 1 pixel, Shift+arrows by 10 (↑ is +y, the window’s y points up).',
      'The number fields set the end points exactly: whole numbers 0 … 399 for x and 0 … 249 for y (the canvas is 400 × 250); a value outside is refused with a message and the line keeps its last valid end points.',
      'Zoom 1× … 16× and the pixel grid (from 4×) show single pixels, with the ideal line drawn over them from 4×; a zoom change scrolls the page so that the line stays on screen (its middle, when the whole line no longer fits).',
      'Export state / Import state… (above the page) save and reload the end points as JSON.',
    ],
  },
  polygon: {
    asks: 'Enter a convex polygon, compute the equations of its edges, test whether a point is inside and fill it scanline by scanline (assignment 3.5).',
    formulas: [
      {
        tex: 'b_i = V_i \\times V_{i+1}:\\; a_i = y_i - y_{i+1},\\; b_i = -x_i + x_{i+1},\\; c_i = x_iy_{i+1} - x_{i+1}y_i',
        note: 'edge equations (3.1)',
      },
      { tex: '(\\forall i)\\,(V_j\\, b_i < 0),\\; j = i+2', note: 'clockwise criterion (3.2)' },
      {
        tex: '(\\forall i)\\,(V b_i < 0) \\Rightarrow V \\text{ inside};\\quad (\\exists i)\\,(V b_i > 0) \\Rightarrow V \\text{ outside}',
        note: 'point test (3.3, 3.4)',
      },
    ],
    tryThis: [
      'Enter the vertices counter-clockwise: the list is reversed.',
      'Put the test point exactly on an edge.',
      'Step through the fill scanline by scanline and watch L and D.',
    ],
    controls: [
      'Mouse: click to add a vertex; click the first vertex, double-click or press Enter to close. Drag a vertex to move it; Backspace removes the last one. Shift+click (or click adds: the test point) places the test point.',
      'Keyboard: Tab to the canvas; an orange cursor appears. ← → ↑ ↓ move it by 1 pixel, Shift+arrows by 10. Enter or Space adds a vertex at the cursor (on V0 it closes the polygon; in test-point mode it places V); Home jumps to V0; C closes; T places the test point V at the cursor. Enter or Space on a vertex picks it up: the arrows carry it, Enter, Space or Escape puts it down.',
      'Backspace removes the last vertex (and reopens the polygon), Delete clears it; ] and [ step the scanline walk up and down from y_min, \\ fills every scanline again.',
      'Save vertices downloads polygon.txt (one “x y” per line, “T x y” is V); Open vertices… or dropping a file on the canvas loads one. A bad line is named by its number and nothing changes.',
      'Limits: at most 64 vertices, whole-number coordinates on the 360 × 380 canvas; more is refused with a message.',
    ],
  },
  body: {
    asks: 'Read a body from an OBJ file, compute the plane equation of every face and decide whether a point V is inside the body; draw it with z = 0 (assignment 4.10).',
    formulas: [
      {
        tex: 'A = (y_2-y_1)(z_3-z_1) - (z_2-z_1)(y_3-y_1),\\; \\dots,\\; D = -x_1A - y_1B - z_1C',
        note: 'plane coefficients (step 2 of 4.10)',
      },
      { tex: 'V R = Ax + By + Cz + D \\;\\{>0 \\text{ above},\\; =0 \\text{ in},\\; <0 \\text{ below}\\}', note: 'point and plane (4.9)' },
      {
        tex: '(\\forall i)(V R_i < 0) \\Rightarrow \\text{inside}; \\quad (\\exists i)(V R_i > 0) \\Rightarrow \\text{outside}',
        note: 'point in a convex body (4.12, 4.13)',
      },
    ],
    tryThis: [
      'Choose the torus and put V in its hole: it is outside, found by ray casting.',
      'Drop your own .obj file on the page; a broken line is named with its number.',
    ],
    controls: [
      'Choose a body, or drop / pick an .obj file (up to 64 MB and 1.5 million triangles; above 1 MB it is read in the background with a Cancel button). The last file is kept in this browser (up to 16 MB) and comes back after a reload.',
      'Type the test point V in the fields, or Tab to the drawing: ←/→/↑/↓ move V in the drawn plane by 1/100 of the body (Shift: ten times), Page Up / Page Down along the dropped axis, Home (or C) puts V back at the centre.',
      'Tab / Shift+Tab reach every control; Enter or Space opens the file picker.',
    ],
  },
  projection: {
    asks: 'From the eye O and the gaze point G build the view transformation T = T1 T2 T3 T4 T5 and the perspective projection P, then project a polygon and a body (assignment 5.3).',
    formulas: [
      { tex: 'T = T_1T_2T_3T_4T_5', note: 'view transformation (5.6): translate O to the origin, two rotations, swap and mirror the axes' },
      { tex: 'H = |O - G|', note: 'distance to the projection plane (5.8)' },
      { tex: 'x_p = \\frac{x_0}{z_0}H,\\quad y_p = \\frac{y_0}{z_0}H', note: 'perspective projection (5.9)' },
    ],
    tryThis: [
      'Put the eye straight above the gaze: α is undefined and the page says which α it uses.',
      'Orbit the eye by dragging and compare our projected vertices with WebGL’s.',
    ],
    controls: [
      'Drag on either view to orbit the eye around the gaze; the wheel moves it closer or farther.',
      'Keyboard: Tab to a view, then ←/→ turn the eye around the gaze by 5°, ↑/↓ raise / lower it (Shift: 15°), + or Page Up moves it closer, − or Page Down farther.',
      'Eye and gaze fields; “Save scene…” downloads the scene as a text file (eye, gaze, v lines or body NAME); open or drop a scene file or an .obj (the last .obj is kept in this browser up to 16 MB).',
    ],
  },
  bezier: {
    asks: 'Draw a spatial Bezier curve from its control polygon (t from 0 to 1 in steps of 0.01) and use it as the path of the eye around the body of lab 4, drawn as a wireframe with the back faces removed (assignment 6.3).',
    formulas: [
      { tex: 'p(t) = \\sum_{i=0}^n r_i\\, b_{i,n}(t),\\quad b_{i,n}(t) = \\binom{n}{i} t^i (1-t)^{n-i}', note: 'Bernstein form (4), (5)' },
      {
        tex: 'p(t) = \\sum_{i=0}^n a_i f_{i,n}(t),\\quad f_{i,n} = (1-t)f_{i,n-1} + t f_{i-1,n-1}',
        note: 'Bezier weight functions (1), (3)',
      },
    ],
    tryThis: [
      'Switch between the three evaluation methods: the largest difference stays near 1e-15.',
      'Drag a control point while the camera flies.',
    ],
    controls: [
      'Click to add a control point, drag to move it, Delete / Backspace removes the selected one.',
      'Keyboard, with a view focused (Tab): [ / ] select the previous / next point, Escape none; arrows nudge the selected point by 0.1 (Shift: 1) in that view’s plane, or move the orange keyboard cursor of the top view when none is selected; Enter (or Insert, A) adds a point at the cursor; Delete removes the selected point.',
      'Space plays / pauses, Home / End put t at 0 / 1 (on the views and the camera view); the t slider takes the arrow keys.',
      '“Save points…” downloads the control points as a point-list file; open or drop one on the editor or the points panel (at most 100 points). An .obj dropped on the camera flight is kept in this browser (up to 16 MB).',
    ],
  },
  shading: {
    asks: 'Place the body in [−1, 1], view it through the camera of lab 5, remove the back faces, and shade it with constant and Gouraud shading (and Phong) under a point light (assignment 7.6), compared with WebGL.',
    formulas: [
      {
        tex: '\\mathbf{a}\\cdot\\mathbf{b} = |\\mathbf{a}||\\mathbf{b}|\\cos\\alpha',
        note: 'back face when the angle between the normal and the vector to the eye exceeds 90° (7.1)',
      },
      {
        tex: '\\mathbf{n}_A = \\tfrac{1}{k}\\sum_{j=1}^{k} \\mathbf{n}_j',
        note: 'vertex normal: the average of the face normals around it (7.4)',
      },
      { tex: 'I = I_a k_a + I_i\\,k_d\\,(\\mathbf{L}\\cdot\\mathbf{N})', note: 'ambient and diffuse (7.7)' },
      {
        tex: 'I = I_a k_a + \\frac{I_i}{r+k}\\big(k_d(\\mathbf{L}\\cdot\\mathbf{N}) + k_s(\\mathbf{R}\\cdot\\mathbf{V})^n\\big)',
        note: 'with the specular and distance terms (7.9, 7.10)',
      },
    ],
    tryThis: [
      'Turn the z-buffer off on the torus (Z on the image) and see far faces painted over near ones.',
      'Compare constant, Gouraud and Phong on the icosphere (keys 2, 3, 4).',
      'Set the rear faces to “nothing” and the z-buffer off: the painter’s order shows the far side.',
    ],
    controls: [
      'Mouse: drag the image to orbit the eye about the gaze, drag the yellow light marker to move the light, the wheel zooms; drop or open an .obj (up to 64 MB and 300 000 triangles; the last one is kept in this browser, Reset brings the bunny back).',
      'Keyboard: Tab to our image (a blue ring shows the focus), then ← → ↑ ↓ orbit the eye, Shift + arrows move the light, + / − zoom.',
      'On the image: 1 wireframe, 2 constant, 3 Gouraud, 4 Phong; B rear-face removal off / on; Z the z-buffer. Every other control is reached by Tab and used with Space, Enter or the arrows.',
    ],
  },
  fractals: {
    asks: 'Colour each pixel by how fast z → z² + c escapes: the Mandelbrot set (z0 = 0, c from the pixel) and the Julia set (z0 from the pixel, c fixed), as in assignment 8.',
    formulas: [
      {
        tex: 'u_0 = \\frac{u_{max} - u_{min}}{x_{max}}\\,x_0 + u_{min},\\quad v_0 = \\frac{v_{max} - v_{min}}{y_{max}}\\,y_0 + v_{min}',
        note: 'pixel to complex plane (1)',
      },
      {
        tex: 'z_{n+1} = z_n^2 + c,\\quad \\text{while } |z_n| < \\varepsilon \\text{ and } k < m',
        note: 'the escape-time procedure (8.3)',
      },
    ],
    tryThis: [
      'Click on the Mandelbrot set to pick c for the Julia set: inside it the Julia set is connected.',
      'Raise m to 256 and zoom into the seahorse valley near −0.75 + 0.1i.',
      'Zoom in until float64 runs out: the page stops and says so.',
    ],
    controls: [
      'Mouse: the wheel zooms about the cursor, drag pans, Shift-drag zooms into a rectangle, a click on the Mandelbrot view picks c (Alt + hover picks it live).',
      'Keyboard: Tab to a view (a ring and a cursor at the centre show the focus), then + / − zoom about the centre, arrows pan a tenth of the view (Shift: half), Enter picks the centre as c, R or Home back to the example view.',
      'Back / Forward walk the views you visited. Limits: resolution up to 2048 × 2048 on the page (8192 for the PNG export), m up to 100 000, all rendered in background workers.',
    ],
  },
};
