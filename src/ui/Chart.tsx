/**
 * One Plotly chart: drawn with Plotly.react when its figure changes and it
 * is on screen (or about to be: a chart scrolled to later draws then, so
 * typing never waits on charts nobody sees), with PNG and CSV export.
 * Plotly itself is fetched on first use.
 */
import { useEffect, useRef, useState } from "react";
import type { Figure } from "../figures/figure";
import { textDownload } from "./download";
import { plotly, type PlotlyApi, type PlotlyElement } from "./plotlyLoader";

export interface ChartProps {
  figure: Figure;
  title: string;
  /** File name stem for PNG and CSV. */
  name: string;
  testId?: string;
  /** Called with the plot element after every draw (the drag handler needs it). */
  onDrawn?(el: HTMLElement): void;
}

const CONFIG = {
  responsive: true,
  displaylogo: false,
  modeBarButtonsToRemove: ["select2d", "lasso2d"],
};

/**
 * Everything about a figure but its numbers: when only x and y change, the
 * chart takes Plotly.animate without a redraw (trace paths move; axes, ticks,
 * legend and text stay), about half the cost of a full react.
 */
function shapeKey(f: Figure): string {
  return JSON.stringify([
    f.layout,
    f.data.map((t) => {
      const { x: _x, y: _y, customdata: _c, ...rest } = t;
      return rest;
    }),
  ]);
}
const FAST = {
  transition: { duration: 0 },
  frame: { duration: 0, redraw: false },
  mode: "immediate",
};

/**
 * Plotly.animate moves the traces in the microtasks after the call and says
 * so with plotly_animated, still before the browser paints; its promise
 * resolves only after a timeout past that paint. The chart counts as drawn at
 * the event (whichever comes first), so what waits on a draw (the drag
 * handler, the next figure) does not wait a frame more than the pixels do.
 */
function animated(P: PlotlyApi, el: PlotlyElement, frame: unknown): Promise<void> {
  return new Promise<void>((resolve, reject) => {
    const done = () => {
      el.removeListener?.("plotly_animated", done);
      resolve();
    };
    el.on?.("plotly_animated", done);
    P.animate(el, frame, FAST).then(done, reject);
  });
}

/** How far outside the viewport a chart already draws (px). */
const AHEAD = "100px";

export function Chart({ figure, title, name, testId, onDrawn }: ChartProps) {
  const box = useRef<HTMLElement>(null);
  const el = useRef<HTMLDivElement>(null);
  const [visible, setVisible] = useState(false);
  const [ready, setReady] = useState(false);
  const [failed, setFailed] = useState<string | null>(null);
  const drawn = useRef<Figure | null>(null);
  const drawnShape = useRef<string>("");
  const onDrawnRef = useRef(onDrawn);
  onDrawnRef.current = onDrawn;

  useEffect(() => {
    const node = box.current;
    if (!node) return;
    if (typeof IntersectionObserver === "undefined") return setVisible(true);
    const io = new IntersectionObserver((es) => setVisible(es.some((e) => e.isIntersecting)), {
      rootMargin: AHEAD,
    });
    io.observe(node);
    return () => io.disconnect();
  }, []);

  useEffect(() => {
    if (!visible || drawn.current === figure) return;
    let live = true;
    plotly()
      .then(async (P) => {
        if (!live || !el.current) return;
        const t0 = performance.now();
        const key = shapeKey(figure);
        if (key === drawnShape.current) {
          const data = figure.data.map((t) => ({ x: t.x, y: t.y, customdata: t.customdata }));
          await animated(P, el.current, { data, traces: data.map((_, i) => i) });
        } else {
          drawnShape.current = key;
          el.current.dataset.fullDraws = String(Number(el.current.dataset.fullDraws ?? 0) + 1);
          await P.react(el.current, figure.data, figure.layout, {
            ...CONFIG,
            toImageButtonOptions: { filename: name },
          });
        }
        // a User Timing entry per draw: the performance run reads them
        performance.measure(`chart ${name}`, { start: t0 });
        if (!live) return;
        drawn.current = figure;
        setReady(true);
        el.current.dataset.drawn = String(Number(el.current.dataset.drawn ?? 0) + 1);
        onDrawnRef.current?.(el.current);
      })
      .catch((e: unknown) => live && setFailed(e instanceof Error ? e.message : String(e)));
    return () => {
      live = false;
    };
  }, [figure, name, visible]);

  useEffect(() => {
    const node = el.current;
    return () => {
      if (node) void plotly().then((P) => P.purge(node));
    };
  }, []);

  return (
    <figure className="chart" data-testid={testId} ref={box}>
      <figcaption>
        <span>{title}</span>
        <span className="chart-actions">
          <button
            type="button"
            disabled={!ready}
            onClick={() =>
              el.current &&
              void plotly().then((P) =>
                P.downloadImage(el.current!, { format: "png", filename: name }),
              )
            }
          >
            PNG
          </button>
          <button type="button" onClick={() => textDownload(figure.csv, `${name}.csv`, "text/csv")}>
            CSV
          </button>
        </span>
      </figcaption>
      {!ready && !failed && <p className="muted chart-loading">loading chart…</p>}
      {failed && <p className="field-error">chart could not be drawn: {failed}</p>}
      <div
        ref={el}
        className="plot"
        // the chart's height is kept before it draws, so the page does not jump
        style={{ minHeight: Number(figure.layout.height) || undefined }}
      />
    </figure>
  );
}
