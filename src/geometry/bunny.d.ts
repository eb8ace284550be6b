// The npm package `bunny` (CommonJS): the Stanford bunny as vertex positions and triangle cells.
declare module 'bunny' {
  export const positions: number[][];
  export const cells: number[][];
}
