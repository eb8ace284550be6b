// placeholder until this lab's checks are written
import type { CheckSpec } from '../types.ts';

export const specs: CheckSpec[] = [];
