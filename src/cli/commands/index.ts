// The icg commands: one small module each, over the core only. Add a command by adding it here.
import type { Io } from '../io.ts';
import { fractalCommand } from './fractal.ts';
import { vectorsCommand, solveCommand, barycentricCommand } from './lab1.ts';
import { lineCommand } from './line.ts';
import { polygonCommand } from './polygon.ts';
import { bezierCommand } from './bezier.ts';
import { bodyCommand } from './body.ts';
import { projectCommand } from './project.ts';
import { renderCommand } from './render.ts';

export interface Command {
  name: string;
  /** One line: name and arguments. */
  usage: string;
  run(args: string[], io: Io): void | Promise<void>;
}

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
];
