// plotly.js-basic-dist-min ships no types; src/ui/plot/plotly.ts narrows the few calls
// the app makes.
declare module "plotly.js-basic-dist-min";
