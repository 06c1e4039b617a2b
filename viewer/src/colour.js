// colours shared by the 2-D and 3-D scenes
/// Colour of a normal force: grey at or below 0 (no contact), blue at f_min, green at f_dm,
/// red at f_max and above.
export function forceColour(f, force) {
  if (!(f > 0)) return [150, 150, 150];
  const lerp = (a, b, s) => a.map((v, i) => Math.round(v + (b[i] - v) * s));
  const blue = [40, 90, 220], green = [30, 170, 60], red = [220, 30, 30];
  if (f <= force.desired) return lerp(blue, green, Math.max(0, f - force.min) / Math.max(1e-9, force.desired - force.min));
  return lerp(green, red, Math.min(1, (f - force.desired) / Math.max(1e-9, force.max - force.desired)));
}

