/**
 * One chart draw per animation frame across all paced charts: the live view
 * updates several charts from one snapshot, and drawn in one frame they would
 * make one long task. A newer job for the same chart replaces the waiting one
 * (which is told, so a draw waiting on it can give way).
 */
interface Job {
  run(): void;
  dropped?(): void;
}
const queue = new Map<HTMLElement, Job>();
let scheduled = false;

function run() {
  const first = queue.entries().next();
  if (first.done) {
    scheduled = false;
    return;
  }
  const [el, job] = first.value;
  queue.delete(el);
  job.run();
  if (queue.size) requestAnimationFrame(run);
  else scheduled = false;
}

export function paced(el: HTMLElement, job: () => void, dropped?: () => void): void {
  queue.get(el)?.dropped?.();
  // a replaced job keeps its place in the line: a chart redrawn often is not starved
  queue.set(el, { run: job, dropped });
  if (scheduled) return;
  scheduled = true;
  requestAnimationFrame(run);
}

/** Drops the waiting job of `el` (it is unmounting). */
export function paceCancelled(el: HTMLElement): void {
  queue.get(el)?.dropped?.();
  queue.delete(el);
}

/** Resolves in a later frame of the paced line (rejects if a newer job for `el` replaces it). */
export const pacedTurn = (el: HTMLElement): Promise<void> =>
  new Promise<void>((resolve, reject) => paced(el, resolve, () => reject(new Error("replaced"))));
