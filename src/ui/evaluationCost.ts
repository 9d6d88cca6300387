/**
 * What an evaluation of a scenario's shape cost last time. Evaluations known
 * to take well under a frame run on the page (no worker round trip before the
 * numbers move); anything unknown or slower goes to the worker, so a long
 * digital-filter integral never blocks typing.
 */
import type { Scenario } from "../model/scenario";

/** Below this (ms, measured) an evaluation runs on the main thread. */
export const INLINE_MS = 2;

/** The parts of a scenario that decide the cost: the chain's structure, the profile's size, tol. */
export function costKey(s: Scenario, tol: number): string {
  const stages = s.filter.map((f) =>
    f.type === "fir"
      ? `fir${f.taps.length}@${f.fsHz}`
      : f.type === "movingAverage"
        ? `ma${f.length}x${f.count}@${f.fsHz}`
        : f.type,
  );
  const asd = s.asd
    ? s.asd.form === "points"
      ? s.asd.points.length
      : s.asd.segments.length + 1
    : 0;
  return `${stages.join(",")}|${asd}|${s.rotation ? 1 : 0}|${tol}`;
}

const costs = new Map<string, number>();

export function costRemembered(key: string, ms: number): void {
  // the latest run decides: a slow one sends the next evaluation of that shape to the
  // worker, and a fast one brings it back. Keeping the worst would keep every shape in
  // the worker for good after its first, cold-JIT run there (13 ms for the case study,
  // then 0.3 ms), and each keystroke would pay a worker round trip (about 10 ms).
  costs.delete(key);
  costs.set(key, ms);
  if (costs.size > 500) costs.delete(costs.keys().next().value!);
}

export const costKnown = (key: string): number | undefined => costs.get(key);
