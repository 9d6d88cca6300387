import { spawnSync } from "node:child_process";
import { join } from "node:path";
import { describe, expect, test } from "vitest";

const root = join(import.meta.dirname, "..", "..");
const scenario = JSON.stringify({
  version: 1,
  gyro: { rnd: { value: 0.008, unit: "dps/rtHz" } },
  filter: [{ type: "pole", fHz: 720 }],
});
const run = (args: string[]) =>
  spawnSync(process.execPath, [join(root, "bin", "gyronoise.mjs"), "sweep", "-", ...args], {
    cwd: root,
    input: scenario,
    encoding: "utf8",
  });

describe("gyronoise sweep", () => {
  test("finds the widest two-pole cutoff under the target: RND sqrt(1.22 fc) = target", () => {
    const r = run([
      "--family",
      "twoPoles",
      "--from",
      "10",
      "--to",
      "500",
      "--control",
      "5",
      "--target",
      "0.1",
      "--format",
      "json",
    ]);
    expect(r.status).toBe(0);
    const out = JSON.parse(r.stdout);
    // eq. 1 and 3: fc = (target / RND)^2 / 1.2203
    const want = (0.1 / 0.008) ** 2 / (Math.PI / 4 / Math.sqrt(Math.SQRT2 - 1));
    expect(Math.abs(out.best.cutoffHz - want) / want).toBeLessThan(1e-3);
    expect(out.best.totalRmsDps).toBeLessThanOrEqual(0.1 * (1 + 1e-9));
  }, 20_000);

  test("names a bad flag", () => {
    const r = run(["--family", "twoPoles", "--from", "10", "--to", "5", "--control", "5"]);
    expect(r.status).not.toBe(0);
    expect(r.stderr).toMatch(/--to: must be above/);
    // the flag names the field once: "--control: must be > 0", not "--control: controlHz must be > 0"
    const c = run(["--family", "twoPoles", "--from", "10", "--to", "500", "--control", "0"]);
    expect(c.status).not.toBe(0);
    expect(c.stderr).toMatch(/^gyronoise sweep: --control: must be > 0$/m);
  }, 20_000);
});
