/**
 * One chart draw per animation frame across all paced charts: the live view
 * updates several charts from one snapshot, and drawn in one frame they would
 * make one long task. A newer job for the same chart replaces the waiting one.
 */
const queue = new Map<HTMLElement, () => void>();
let scheduled = false;

function run() {
  const first = queue.entries().next();
  if (first.done) {
    scheduled = false;
    return;
  }
  const [el, job] = first.value;
  queue.delete(el);
  job();
  if (queue.size) requestAnimationFrame(run);
  else scheduled = false;
}

export function paced(el: HTMLElement, job: () => void): void {
  queue.set(el, job);
  if (scheduled) return;
  scheduled = true;
  requestAnimationFrame(run);
}

/** Drops the waiting job of `el` (it is unmounting). */
export function paceCancelled(el: HTMLElement): void {
  queue.delete(el);
}
