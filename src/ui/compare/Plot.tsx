/** A compare-view chart: the plot at a fixed height, labelled for screen readers. */
import type { Figure } from "../../figures/compare/common";
import { Plot as BasePlot } from "../plot/Plot";

export interface PlotProps {
  figure: Figure;
  /** Read by screen readers in place of the chart. */
  label: string;
  testId?: string;
  height?: number;
}

export function Plot({ figure, label, testId, height = 420 }: PlotProps) {
  return (
    <figure className="gn-plot" aria-label={label} data-testid={testId}>
      <BasePlot figure={figure} name={testId ?? "gyronoise-compare"} height={height} />
    </figure>
  );
}
