import { useEffect, useRef, useState } from "react";
import type { Figure } from "../../figures/compare/common";

interface PlotlyLike {
  react(el: HTMLElement, data: unknown[], layout: unknown, config?: unknown): Promise<unknown>;
  purge(el: HTMLElement): void;
}

let plotly: Promise<PlotlyLike> | null = null;

/** Plotly is large: it loads with the first compare chart, not with the page. */
function loadPlotly(): Promise<PlotlyLike> {
  plotly ??= import("plotly.js-basic-dist-min").then(
    (m: { default?: PlotlyLike } & PlotlyLike) => m.default ?? m,
  );
  return plotly;
}

const CONFIG = { displaylogo: false, responsive: true };

export interface PlotProps {
  figure: Figure;
  /** Read by screen readers in place of the chart. */
  label: string;
  testId?: string;
  height?: number;
}

export function Plot({ figure, label, testId, height = 420 }: PlotProps) {
  const ref = useRef<HTMLDivElement>(null);
  const [failed, setFailed] = useState<string | null>(null);
  const [drawn, setDrawn] = useState(false);

  useEffect(() => {
    let live = true;
    loadPlotly().then(
      (P) => {
        if (!live || !ref.current) return;
        P.react(
          ref.current,
          figure.data,
          { ...figure.layout, height, autosize: true },
          CONFIG,
        ).then(() => live && setDrawn(true));
      },
      (e: unknown) => live && setFailed(e instanceof Error ? e.message : String(e)),
    );
    return () => {
      live = false;
    };
  }, [figure, height]);

  useEffect(() => {
    const el = ref.current;
    return () => {
      if (el) void loadPlotly().then((P) => P.purge(el));
    };
  }, []);

  return (
    <figure
      className="gn-plot"
      aria-label={label}
      data-testid={testId}
      data-drawn={drawn ? "yes" : "no"}
    >
      {failed ? (
        <p role="alert">The chart could not load: {failed}</p>
      ) : (
        <div ref={ref} style={{ minHeight: height }} />
      )}
    </figure>
  );
}
