// Live plots fed by the stream: the force error inside its PPC band (with ±D), the pressing
// force against its target, the tool's position and speed, the constraint residuals.

import { $, fmt } from "./dom.js";
import { TimePlot } from "./plots.js";

const C = { blue: "#1f6fb2", red: "#c0392b", green: "#2e8b57", orange: "#d9822b", grey: "#7f8c99", purple: "#7d4cb3" };
const FORCE_PARAMETERS = ["force", "press_force", "torque"];

export class LivePlots {
  constructor(targetOf) {
    this.targetOf = targetOf; // band path -> target force [N] of the pushing skill, or null
    this.band = new TimePlot($("plot-band"), {
      title: "Force error in the PPC band", unit: "N",
      series: [
        { name: "lower", label: "band", color: "#7fa8d1" },
        { name: "upper", label: "", color: "#7fa8d1" },
        { name: "dplus", label: "+D", color: C.grey, dash: [4, 3] },
        { name: "dminus", label: "−D", color: C.grey, dash: [4, 3] },
        { name: "error", label: "error", color: C.red },
      ],
      band: ["lower", "upper"],
    });
    this.force = new TimePlot($("plot-force"), {
      title: "Pressing force vs target", unit: "N",
      series: [
        { name: "target", label: "target", color: C.grey, dash: [5, 3] },
        { name: "force", label: "measured", color: C.blue },
      ],
    });
    this.tool = new TimePlot($("plot-tool"), {
      title: "Tool: height and speed", unit: "m, m/s",
      series: [
        { name: "z", label: "z [m]", color: C.green },
        { name: "speed", label: "speed [m/s]", color: C.orange },
      ],
    });
    this.residuals = new TimePlot($("plot-residuals"), {
      title: "Constraint residuals per solver level", unit: "",
      series: [0, 1, 2, 3].map((l) => ({ name: `l${l}`, label: `L${l}`, color: [C.red, C.blue, C.green, C.purple][l] })),
    });
    this.band.idle = "no force band (starts when a push skill runs)";
    this.force.idle = "no push skill active";
    this.last = null;
  }

  clear() {
    for (const p of [this.band, this.force, this.tool, this.residuals]) p.clear();
    this.last = null;
  }

  onFrame(f) {
    const t = f.t;
    const band = (f.bands || [])[0];
    if (band) {
      this.band.push(t, { error: band.error, upper: band.upper, lower: band.lower, dplus: band.steady, dminus: -band.steady });
      const target = this.targetOf(band.path);
      if (target !== null) this.force.push(t, { target, force: target + band.error });
      $("band-readout").textContent = `e = ${fmt(band.error, 2)} N  band [${fmt(band.lower, 2)}, ${fmt(band.upper, 2)}] N  D = ${fmt(band.steady, 1)} N  a = ${fmt(band.a, 4)}` +
        Object.entries(band).filter(([k]) => k.startsWith("n_")).map(([k, v]) => `  ${k.slice(2).replaceAll("_", " ")}: ${v}`).join("");
    }
    if (f.tcp) {
      const p = f.tcp.position;
      let speed = null;
      if (this.last && t > this.last.t) speed = Math.hypot(p[0] - this.last.p[0], p[1] - this.last.p[1], p[2] - this.last.p[2]) / (t - this.last.t);
      this.last = { t, p };
      this.tool.push(t, { z: p[2], speed });
    }
    if (f.constraints && f.constraints.length) {
      const levels = {};
      for (const c of f.constraints) levels[`l${c.level}`] = Math.max(levels[`l${c.level}`] ?? 0, c.residual);
      this.residuals.push(t, levels);
    }
  }
}

// The target of the force skill at `path` from its values (own, then the skill's defaults).
export function forceTarget(node, library) {
  if (!node || node.type !== "skill") return null;
  const skill = library.resolve(node.skill);
  if (!skill) return null;
  const values = { ...skill.values, ...node.values };
  for (const name of FORCE_PARAMETERS) if (typeof values[name] === "number") return values[name];
  return null;
}
