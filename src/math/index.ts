export * as vec3 from './vec3.ts';
export * as vec4 from './vec4.ts';
export * as mat from './mat.ts';
export * as mat3 from './mat3.ts';
export * as mat4 from './mat4.ts';
export { EPSILON, equals, arraysEqual, tidy, formatNumber } from './common.ts';
export { solveLinearSystem, solveThreeEquations, type SolveResult } from './solve.ts';
export { barycentric, type BarycentricResult } from './barycentric.ts';
export { assignment1, ASSIGNMENT1_DEFAULTS, type Assignment1Input, type Assignment1Result } from './assignment1.ts';
