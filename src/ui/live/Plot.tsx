import { useEffect, useRef, useState } from "react";
import { legendOf, type Figure } from "../../figures/live/figures";

interface PlotlyLike {
  react(el: HTMLElement, data: unknown[], layout: unknown, config?: unknown): Promise<unknown>;
  animate(el: HTMLElement, frame: unknown, opts: unknown): Promise<unknown>;
  relayout(el: HTMLElement, update: Record<string, unknown>): Promise<unknown>;
  Plots: { resize(el: HTMLElement): unknown };
  purge(el: HTMLElement): void;
}

let plotly: Promise<PlotlyLike> | null = null;

/** Plotly is large: it loads the first time a live chart is shown, not with the page. */
export function loadPlotly(): Promise<PlotlyLike> {
  plotly ??= import("plotly.js-basic-dist-min").then(
    (m: { default?: PlotlyLike } & PlotlyLike) => m.default ?? m,
  );
  return plotly;
}

/**
 * One redraw per animation frame across all charts: two charts updated by the
 * same snapshot are drawn in separate frames, so no single task grows long.
 */
const queue = new Map<HTMLElement, () => void>();
let scheduled = false;
function schedule(el: HTMLElement, job: () => void) {
  queue.set(el, job); // a newer figure for the same chart replaces the waiting one
  if (scheduled) return;
  scheduled = true;
  const run = () => {
    const first = queue.entries().next();
    if (first.done) {
      scheduled = false;
      return;
    }
    const [key, fn] = first.value;
    queue.delete(key);
    fn();
    if (queue.size) requestAnimationFrame(run);
    else scheduled = false;
  };
  requestAnimationFrame(run);
}

const CONFIG = { displaylogo: false, responsive: true };

/** Everything of a figure but its numbers: while it stays the same, only the traces' data moved. */
function shapeKey(f: Figure): string {
  const { hovermode: _hover, ...layout } = f.layout;
  return JSON.stringify([
    layout,
    f.data.map((t) => [t.type, t.mode, t.name, t.line, t.marker, t.showlegend, t.hovertemplate]),
  ]);
}

/**
 * New data on an unchanged chart goes through animate without a redraw: it
 * moves the trace paths and skips axes, ticks and text, half the cost of a
 * full react. Anything else (ranges, traces, styles) takes the full react.
 */
const FAST = {
  transition: { duration: 0 },
  frame: { duration: 0, redraw: false },
  mode: "immediate",
};
const drawnKey = new WeakMap<HTMLElement, string>();
const hoverOf = new WeakMap<HTMLElement, unknown>();

function draw(P: PlotlyLike, el: HTMLElement, f: Figure): Promise<unknown> {
  const key = shapeKey(f);
  if (drawnKey.get(el) === key && f.data.length > 0) {
    const data = f.data.map((t) => ({ x: t.x, y: t.y }));
    const moved = P.animate(el, { data, traces: data.map((_, i) => i) }, FAST);
    // hover on or off is a modebar-level change in Plotly, not a redraw
    const hover = f.layout.hovermode;
    if (hoverOf.get(el) !== hover) {
      hoverOf.set(el, hover);
      return moved.then(() => P.relayout(el, { hovermode: hover }));
    }
    return moved;
  }
  hoverOf.set(el, f.layout.hovermode);
  drawnKey.set(el, key);
  el.dataset.fullDraws = String(Number(el.dataset.fullDraws ?? "0") + 1);
  return P.react(el, f.data, f.layout, CONFIG);
}

export interface PlotProps {
  figure: Figure;
  /** Read by screen readers in place of the chart. */
  label: string;
  testId?: string;
  onDrawn?: () => void;
}

export function Plot({ figure, label, testId, onDrawn }: PlotProps) {
  const ref = useRef<HTMLDivElement>(null);
  const [failed, setFailed] = useState<string | null>(null);

  useEffect(() => {
    let live = true;
    loadPlotly().then(
      (P) => {
        const el = ref.current;
        if (!live || !el) return;
        schedule(el, () => {
          if (!live) return;
          const t0 = performance.now();
          void draw(P, el, figure).then(
            () => {
              // visible in the browser's performance timeline, where the load test reads it
              performance.measure("live-plot", { start: t0, end: performance.now() });
              // counted on the element: the performance test reads redraws per second from it
              el.dataset.draws = String(Number(el.dataset.draws ?? "0") + 1);
              onDrawn?.();
            },
            () => {
              // an animation cut short by the next frame is no failure: the next one draws
              drawnKey.delete(el);
            },
          );
        });
      },
      (e: unknown) => setFailed(e instanceof Error ? e.message : String(e)),
    );
    return () => {
      live = false;
    };
  }, [figure, onDrawn]);

  // Plotly follows the window's size, not its box's: a grid that reflows
  // (a second chart appearing) would leave it too wide, clipped by the containment
  useEffect(() => {
    const el = ref.current;
    if (!el || typeof ResizeObserver === "undefined") return;
    let width = el.clientWidth;
    const ro = new ResizeObserver(() => {
      if (el.clientWidth === width || !drawnKey.has(el)) return;
      width = el.clientWidth;
      schedule(el, () => void loadPlotly().then((P) => P.Plots.resize(el)));
    });
    ro.observe(el);
    return () => ro.disconnect();
  }, []);

  useEffect(() => {
    const el = ref.current;
    return () => {
      if (el) {
        queue.delete(el);
        void loadPlotly().then((P) => P.purge(el));
      }
    };
  }, []);

  const legend = legendOf(figure);
  return (
    <figure className="live-plot" aria-label={label} style={{ margin: 0 }}>
      {failed ? <p role="alert">The chart could not load: {failed}</p> : null}
      <div ref={ref} data-testid={testId} className="live-plot-area" />
      {legend.length ? (
        <ul className="live-legend" aria-label={`${label}: legend`}>
          {legend.map((l) => (
            <li key={l.name}>
              <span
                aria-hidden="true"
                className="live-swatch"
                style={{ borderTopColor: l.color, borderTopStyle: l.dash ? "dashed" : "solid" }}
              />{" "}
              {l.name}
            </li>
          ))}
        </ul>
      ) : null}
    </figure>
  );
}
