// The timeline under the player (the paper's Fig. 2): each foot's contacts as bars, for the
// input and the output, and their forward hip velocity as curves, with the current frame.

const ROWS = [
  ["input", 0, "input left"], ["input", 1, "input right"],
  ["output", 0, "output left"], ["output", 1, "output right"],
];
const COLORS = { input: "#455a64", output: "#d84315" };

// tracks: {input?: {contacts, hip, seconds}, output?: {...}}; contacts per frame [l, r] over
// `seconds`; hip: [x, y, z] per frame at 30 fps.
export function drawTimeline(canvas, tracks, seconds, cursorSeconds) {
  const g = canvas.getContext("2d");
  const w = canvas.width, h = canvas.height, left = 90, right = w - 10;
  g.fillStyle = "#eceff1";
  g.fillRect(0, 0, w, h);
  if (!seconds) return;
  const x = (t) => left + ((right - left) * t) / seconds;
  g.font = "11px sans-serif";
  ROWS.forEach(([which, foot, label], r) => {
    const y = 8 + r * 18;
    g.fillStyle = "#555";
    g.fillText(label, 4, y + 10);
    const track = tracks[which];
    if (!track) return;
    const dt = track.seconds / track.contacts.length;
    g.fillStyle = COLORS[which];
    track.contacts.forEach((c, f) => {
      if (c[foot]) g.fillRect(x(f * dt), y, Math.max(1, x((f + 1) * dt) - x(f * dt) + 0.5), 12);
    });
  });
  // Forward hip velocity, both clips on one scale.
  const top = 84, bottom = h - 14;
  const all = ["input", "output"].flatMap((k) => (tracks[k] ? tracks[k].hip.map((v) => v[2]) : []));
  const lo = Math.min(0, ...all), hi = Math.max(1, ...all);
  const y = (v) => bottom - ((bottom - top) * (v - lo)) / (hi - lo);
  g.fillStyle = "#555";
  g.fillText("hip velocity", 4, top + 10);
  g.fillText(`${hi.toFixed(1)} cm/f`, 4, top + 24);
  g.strokeStyle = "#b0bec5";
  g.beginPath();
  g.moveTo(left, y(0));
  g.lineTo(right, y(0));
  g.stroke();
  for (const which of ["input", "output"]) {
    const track = tracks[which];
    if (!track || !track.hip.length) continue;
    g.strokeStyle = COLORS[which];
    g.beginPath();
    track.hip.forEach((v, f) => (f ? g.lineTo(x(f / 30), y(v[2])) : g.moveTo(x(0), y(v[2]))));
    g.stroke();
  }
  g.strokeStyle = "#000";
  g.beginPath();
  g.moveTo(x(cursorSeconds), 4);
  g.lineTo(x(cursorSeconds), h - 4);
  g.stroke();
}
