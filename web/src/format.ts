// Owns how numbers are written on the page: significant digits, SI prefixes, percentages, and
// a unit after every number.

const prefixes = [[1e12, 'T'], [1e9, 'G'], [1e6, 'M'], [1e3, 'k']] as const;

// 3 significant digits, plain notation where that stays short, scientific otherwise.
export function formatNumber(value: number, digits = 3): string {
  if (!Number.isFinite(value)) return String(value);
  if (value === 0) return '0';
  const magnitude = Math.abs(value);
  if (magnitude >= 1e5 || magnitude < 1e-3) {
    return value.toExponential(digits - 1).replace(/\.?0+e/, 'e').replace('e+', 'e');
  }
  const decimals = Math.max(0, digits - 1 - Math.floor(Math.log10(magnitude)));
  return value.toFixed(decimals).replace(/(\.\d*?)0+$/, '$1').replace(/\.$/, '');
}

// A value with its unit, e.g. "24.5 lx".
export function withUnit(value: number, unit: string, digits = 3): string {
  return `${formatNumber(value, digits)} ${unit}`;
}

// A count or rate with an SI prefix as the README writes it, e.g. "1.66 M photons/s".
export function withPrefix(value: number, unit: string): string {
  for (const [scale, prefix] of prefixes) {
    if (Math.abs(value) >= scale) return `${formatNumber(value / scale)} ${prefix} ${unit}`;
  }
  return `${formatNumber(value)} ${unit}`;
}

// A share in (0, 1] as a percentage: whole numbers as the server writes them, one decimal
// below 10 % so that small paths do not all read "0 %".
export function formatPercent(share: number): string {
  const percent = share * 100;
  return `${percent < 9.95 ? percent.toFixed(1) : percent.toFixed(0)} %`;
}

// Seconds as "12.3 s" or "4 min 05 s".
export function formatDuration(seconds: number): string {
  if (seconds < 60) return `${seconds.toFixed(1)} s`;
  const m = Math.floor(seconds / 60);
  return `${m} min ${String(Math.floor(seconds - m * 60)).padStart(2, '0')} s`;
}

// Tick values for a log axis over [min, max]: 1, 2 and 5 times the powers of ten inside it,
// thinned to at most `most`.
export function logTicks(min: number, max: number, most = 6): number[] {
  if (!(min > 0 && max > min)) return [];
  const ticks: number[] = [];
  for (let e = Math.floor(Math.log10(min)); e <= Math.ceil(Math.log10(max)); ++e) {
    for (const m of [1, 2, 5]) {
      const v = Number((m * 10 ** e).toPrecision(3));
      if (v >= min && v <= max) ticks.push(v);
    }
  }
  const decades = ticks.filter((v) => Number(v.toExponential().split('e')[0]) === 1);
  const pick = ticks.length <= most ? ticks : decades.length >= 2 ? decades : ticks;
  const step = Math.ceil(pick.length / most);
  return pick.filter((_, i) => i % step === 0);
}
