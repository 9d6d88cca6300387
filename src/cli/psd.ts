import { welch } from "../dsp/welch";
import { captureFromBytes, captureRate, linkWarning, stdoutWritten } from "./capture";
import { flagNumber, flagString, parseArgs, positive, readInput } from "./args";
import type { Command } from "./commands";

const g = (x: number) => (x === 0 ? "0" : x.toExponential(4));

export const psdCommand: Command = {
  usage: "CAPTURE|- [--nperseg 1024] [--fs HZ] [--format table|json]",
  summary: "Welch PSD of every channel of a capture (scipy's welch: Hann, half overlap, density)",
  async run(argv) {
    const args = parseArgs(argv);
    const format = flagString(args, "format", "table", ["table", "json"]);
    const nperseg = flagNumber(args, "nperseg", 1024, (n) =>
      Number.isInteger(n) && n >= 2 && n <= 1 << 22
        ? null
        : `must be an integer in 2..4194304, not ${n}`,
    );
    const fsFlag = flagNumber(args, "fs", NaN, positive);
    const name = args.positional[0] === "-" ? "standard input" : (args.positional[0] ?? "");
    const cap = captureFromBytes(readInput(args.positional[0]), name);
    const fs = captureRate(cap, name, fsFlag);
    const rows = cap.data[0].length;
    if (rows < nperseg)
      throw new Error(
        `${name}: ${rows} samples, fewer than --nperseg ${nperseg}; record longer or lower --nperseg`,
      );
    const warn = linkWarning(cap, name);
    if (warn) process.stderr.write(warn);
    const psds = cap.data.map((x) => welch(x, fs, { nperseg }));
    const f = psds[0].fHz;
    if (format === "json") {
      const channels: Record<string, number[]> = {};
      cap.header.channels.forEach((c, i) => (channels[c] = Array.from(psds[i].psd)));
      await stdoutWritten(JSON.stringify({ f_hz: Array.from(f), channels }) + "\n");
      return 0;
    }
    const unit = (u: string) => (u ? `${u}^2/Hz` : "1/Hz");
    const head = [
      "f_hz",
      ...cap.header.channels.map((c, i) => `${c} [${unit(cap.header.units[i])}]`),
    ];
    const out = [
      `# Welch PSD: fs ${fs} Hz, nperseg ${nperseg}, ${psds[0].averages} averages, ${rows} samples`,
      head.join("\t"),
    ];
    for (let k = 0; k < f.length; k++)
      out.push([f[k].toFixed(4), ...psds.map((p) => g(p.psd[k]))].join("\t"));
    await stdoutWritten(out.join("\n") + "\n");
    return 0;
  },
};
