/**
 * Plotly, loaded once and only when a chart is first drawn: it is most of
 * the app's JavaScript, and the numbers must not wait for it. The basic
 * bundle (scatter, bar, pie and every layout component) has all the trace
 * types the app draws: 359 KB gzip against the full bundle's 1.38 MB, and
 * fewer registered modules for Plotly's defaults pass on every redraw.
 */

/** A plot element after Plotly has drawn into it: it emits Plotly's events. */
export interface PlotlyElement extends HTMLElement {
  on?(event: string, handler: () => void): void;
  removeListener?(event: string, handler: () => void): void;
}

export interface PlotlyApi {
  animate(el: HTMLElement, frame: unknown, opts: unknown): Promise<unknown>;
  react(el: HTMLElement, data: unknown[], layout: unknown, config?: unknown): Promise<unknown>;
  relayout(el: HTMLElement, update: Record<string, unknown>): Promise<unknown>;
  purge(el: HTMLElement): void;
  downloadImage(el: HTMLElement, opts: { format: string; filename: string }): Promise<unknown>;
  Plots: { resize(el: HTMLElement): unknown };
}

let loading: Promise<PlotlyApi> | null = null;

export function plotly(): Promise<PlotlyApi> {
  loading ??= import("plotly.js-basic-dist-min").then((m) => (m.default ?? m) as PlotlyApi);
  return loading;
}
