// The shared point-list format (lab 5 scenes, lab 6 control polygons): see scene.ts.
export { parsePointList, type PointListResult, MAX_SCENE_CHARS } from './scene.ts';
