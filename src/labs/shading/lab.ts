// Lab 7's facts: the card, the "About this lab" panel, the keys and the page's loader.
import type { LabEntry } from '../types.ts';

export const lab: LabEntry = {
  id: 'shading',
  lab: 7,
  title: 'Shading',
  summary: 'Back-face removal, constant, Gouraud and Phong shading with a z-buffer, beside WebGL.',
  help: {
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
      'Every other control is reached by Tab and used with Space, Enter or the arrows.',
    ],
  },
  keys: {
    focus: 'Tab to our image (a blue ring shows the focus).',
    keys: [
      ['← → ↑ ↓', 'orbit the eye'],
      ['Shift + arrows', 'move the light'],
      ['+ / −', 'zoom'],
      ['1 / 2 / 3 / 4', 'wireframe / constant / Gouraud / Phong'],
      ['B', 'rear-face removal off / on'],
      ['Z', 'the z-buffer off / on'],
    ],
  },
  thumbnail(c, s) {
    const g = c.createRadialGradient(s * 0.38, s * 0.35, s * 0.05, s * 0.5, s * 0.5, s * 0.42);
    g.addColorStop(0, '#ffffff');
    g.addColorStop(1, '#2a3340');
    c.fillStyle = g;
    c.beginPath();
    c.arc(s * 0.5, s * 0.5, s * 0.38, 0, 7);
    c.fill();
  },
  load: () => import('./page.ts'),
};
