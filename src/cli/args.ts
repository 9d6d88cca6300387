/** A small flag parser: `--name value`, `--flag`, and positional arguments. */
import { readFileSync } from "node:fs";

export interface Args {
  positional: string[];
  flags: Map<string, string | true>;
}

export function parseArgs(argv: readonly string[], booleans: readonly string[] = []): Args {
  const positional: string[] = [];
  const flags = new Map<string, string | true>();
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a.startsWith("--") && a.length > 2) {
      const eq = a.indexOf("=");
      if (eq > 0) flags.set(a.slice(2, eq), a.slice(eq + 1));
      else if (booleans.includes(a.slice(2)) || i + 1 >= argv.length) flags.set(a.slice(2), true);
      else flags.set(a.slice(2), argv[++i]);
    } else positional.push(a);
  }
  return { positional, flags };
}

export function flagString(
  args: Args,
  name: string,
  fallback: string,
  allowed?: readonly string[],
): string {
  const v = args.flags.get(name);
  if (v === undefined) return fallback;
  if (v === true) throw new Error(`--${name}: needs a value`);
  if (allowed && !allowed.includes(v))
    throw new Error(`--${name}: must be one of ${allowed.join(", ")}, not ${v}`);
  return v;
}

/** A flagNumber check: the value must be > 0. */
export const positive = (n: number): string | null => (n > 0 ? null : `must be > 0, not ${n}`);

export function flagNumber(
  args: Args,
  name: string,
  fallback: number,
  check?: (n: number) => string | null,
): number {
  const v = args.flags.get(name);
  if (v === undefined) return fallback;
  const n = typeof v === "string" ? Number(v) : NaN;
  if (!Number.isFinite(n)) throw new Error(`--${name}: must be a number, not ${String(v)}`);
  const bad = check?.(n);
  if (bad) throw new Error(`--${name}: ${bad}`);
  return n;
}

/** Read a file, or standard input for "-". */
export function readInput(path: string | undefined): Buffer {
  if (!path) throw new Error("needs a FILE argument, or - for standard input");
  try {
    return readFileSync(path === "-" ? 0 : path);
  } catch (e) {
    throw new Error(`cannot read ${path}: ${(e as NodeJS.ErrnoException).code ?? String(e)}`);
  }
}

export function readJson(path: string | undefined): unknown {
  const text = readInput(path).toString("utf8");
  try {
    return JSON.parse(text);
  } catch (e) {
    throw new Error(
      `${path === "-" ? "standard input" : path}: not JSON (${(e as Error).message})`,
    );
  }
}
