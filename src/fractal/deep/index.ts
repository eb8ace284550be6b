// Lab 8 past float64: deep views by perturbation from one BigInt reference orbit (see view.ts).
export * from './view.ts';
export { parseDecimal, formatDecimal, formatFixed, toFixed, precisionBits, DecimalError } from './decimal.ts';
export { deepZoomAbout, deepPanBy, deepFromFloatView } from './explore.ts';
export { deepWidthProblem, deepCoordinateProblem } from './limits.ts';
