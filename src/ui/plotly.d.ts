// plotly.js-basic-dist-min ships no types; each chart component (Chart.tsx, live/Plot.tsx,
// compare) narrows the few calls it makes.
declare module "plotly.js-basic-dist-min";
