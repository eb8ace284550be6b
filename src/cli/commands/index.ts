// The icg commands: one small module each, over the core only. Add a command by adding it here;
// a command imports its type from ../command.ts and its helpers from ../shared.ts, never this list.
import type { Command } from '../command.ts';
import { fractalCommand } from './fractal.ts';
import { vectorsCommand, solveCommand, barycentricCommand } from './lab1.ts';
import { lineCommand } from './line.ts';
import { polygonCommand } from './polygon.ts';
import { bezierCommand } from './bezier.ts';
import { bodyCommand } from './body.ts';
import { projectCommand } from './project.ts';
import { renderCommand } from './render.ts';
import { checkCommand } from './check.ts';
import { harnessCommand } from './harness.ts';

export const commands: Command[] = [
  vectorsCommand,
  solveCommand,
  barycentricCommand,
  // lab 2, 3
  lineCommand,
  polygonCommand,
  // lab 4, 5
  bodyCommand,
  projectCommand,
  // lab 6
  bezierCommand,
  // lab 7
  renderCommand,
  // lab 8
  fractalCommand,
  // your code, checked against ours (every lab)
  checkCommand,
  harnessCommand,
];
