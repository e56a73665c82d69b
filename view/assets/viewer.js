// The JetDDP run viewer: plays a run folder's trajectory in a three.js scene, with a timeline,
// the controls plotted under it (bounds, zero band, current knot) and the summary.
//
// Input (the page's <script id="jetddp-data" type="application/json">, written by
// view/view_page.cpp):
//   summary  the run's summary.json as is (status, cost, zero counts, names, bounds, beta)
//   scene    the scene description (view/scene.hpp: frames driven by states, shapes,
//            effectors driven by controls, markers, paths) or null (plots only)
//   run      {kind, knots, nx, nu, t (base64 float64 x knots), X (base64 float32, knot-major
//            knots x nx), U (base64 float32, knot-major knots x nu; NaN where a knot has none)}
// Frames are evaluated per knot (forward kinematics in three.js's object tree): a frame's
// origin is fixed in its parent, its joint moves it by the states it names.
//
// Test hooks (URL fragment): #knot=K shows knot K paused; #selftest=A,B&probe=H1,H2 renders
// knots A and B, counts the pixels whose hue is near each probe hue (degrees) and writes a JSON
// report into the element with id jetddp-selftest (errors, first-frame time, non-background fraction,
// the fraction of pixels that differ between A and B, the probe counts and centroids).
(function () {
  "use strict";
  const errors = [];
  window.addEventListener("error", (e) => errors.push(String(e.message || e)));
  const consoleError = console.error.bind(console);
  console.error = (...a) => {
    errors.push(a.map(String).join(" "));
    consoleError(...a);
  };

  const data = JSON.parse(document.getElementById("jetddp-data").textContent);
  const summary = data.summary || {};
  const run = data.run;
  const scene = data.scene;
  const N = run.knots, NX = run.nx, NU = run.nu;

  function decode(b64, Type) {
    const bin = atob(b64);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
    return new Type(bytes.buffer);
  }
  const T = decode(run.t, Float64Array);
  const X = decode(run.X, Float32Array);
  const U = decode(run.U, Float32Array);
  const state = (k, i) => X[k * NX + i];
  const control = (k, j) => U[k * NU + j];

  const controlNames = summary.control_names || [];
  const nameOf = (j) => controlNames[j] || "u" + j;
  const perControl = (v, j, fallback) =>
    Array.isArray(v) && v.length ? (v.length === 1 ? v[0] : v[j]) : fallback;
  const beta = (j) => perControl(summary.beta, j, 0);
  const ref = (j) => perControl(summary.control_reference, j, 0);
  const umin = (j) => perControl(summary.umin, j, -Infinity);
  const umax = (j) => perControl(summary.umax, j, Infinity);
  // The summary's zero rule (io/summarize.hpp): |u - u_ref| <= beta counts as zero.
  const isZero = (k, j) => Math.abs(control(k, j) - ref(j)) <= beta(j);
  const hasControl = (k) => k < N && !Number.isNaN(control(k, 0));
  const usedInRun = [];
  for (let j = 0; j < NU; ++j) {
    usedInRun.push(false);
    for (let k = 0; k < N; ++k)
      if (hasControl(k) && !isZero(k, j)) {
        usedInRun[j] = true;
        break;
      }
  }

  // ---- the page ----
  const el = (tag, cls, parent, text) => {
    const e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  };
  const root = document.getElementById("jetddp-root");
  const view3d = el("div", "view3d", root);
  const corner = el("div", "summary", view3d);
  const legend = el("div", "legend", view3d);
  const bar = el("div", "timeline", root);
  const playButton = el("button", "play", bar, "play");
  const slider = el("input", "scrub", bar);
  slider.type = "range";
  slider.min = 0;
  slider.max = Math.max(0, N - 1);
  slider.value = 0;
  const speed = el("select", "speed", bar);
  for (const s of [0.1, 0.25, 0.5, 1, 2, 4, 10]) {
    const o = el("option", "", speed, s + "x");
    o.value = s;
    if (s === 1) o.selected = true;
  }
  const clock = el("span", "clock", bar);
  const plotBox = el("div", "plots", root);
  const plot = el("canvas", "", plotBox);

  // The summary in a corner: what was solved, how it ended, how sparse it is.
  const fmt = (v, d) => (typeof v === "number" ? Number(v).toPrecision(d || 6) : String(v));
  const lines = [];
  lines.push((summary.problem || "model") + " - " + (summary.solver || "") + ", " +
             (summary.loss || "") + (summary.lambda ? " lambda " + summary.lambda.join(",") : ""));
  if (run.kind === "mpc")
    lines.push("closed loop: " + (summary.cycles || N - 1) + " cycles, goal " +
               (summary.goal_reached ? "reached" : "not reached") +
               (summary.tracking_cost !== undefined ? ", cost " + fmt(summary.tracking_cost) : ""));
  else {
    lines.push((summary.status || "?") + " after " + (summary.iterations || 0) + " iterations");
    if (summary.cost !== undefined) lines.push("cost " + fmt(summary.cost));
  }
  if (summary.num_controls)
    lines.push("zeros " + summary.zero_controls + " of " + summary.num_controls +
               (summary.exact_zero_controls !== undefined
                    ? " (" + summary.exact_zero_controls + " exactly 0)" : ""));
  if (run.kind === "path-cell") lines.push("lambda-path cell " + (run.cell || ""));
  corner.textContent = lines.join("\n");

  // The legend: one chip per control, dimmed while it is zero at the current knot.
  const chips = [];
  const legendTitle = el("div", "legend-title", legend, "controls (dim: zero now)");
  legendTitle.title = "|u - u_ref| <= beta, the summary's zero rule";
  for (let j = 0; j < NU; ++j) {
    const c = el("span", "chip", legend, nameOf(j));
    c.style.borderColor = colourOf(j);
    chips.push(c);
  }

  function colourOf(j) {
    const hue = (j * 137.508) % 360;  // golden angle: neighbours differ
    return "hsl(" + hue.toFixed(0) + ",70%,42%)";
  }

  // ---- the 3-D scene ----
  const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  view3d.insertBefore(renderer.domElement, corner);
  const world = new THREE.Scene();
  world.background = new THREE.Color(0xf4f5f7);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1e4);
  camera.up.set(0, 0, 1);
  world.add(new THREE.HemisphereLight(0xffffff, 0x8890a0, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(3, -4, 6);
  world.add(sun);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);

  const frames = [];    // {origin, motion, joint}
  const effectors = [];  // {object, kind, control, max, length}
  const highlighted = [];  // {mesh, control}
  const v3 = (a) => new THREE.Vector3(a[0], a[1], a[2]);
  const material = (colour, opacity, unlit) => {
    const options = {color: new THREE.Color(colour || "#8a94a6")};
    if (opacity !== undefined && opacity < 1) {
      options.transparent = true;
      options.opacity = opacity;
    }
    // Lambert shading: its shader compiles several times faster than the physically based
    // one, which matters for the first frame on a software renderer.
    return unlit ? new THREE.MeshBasicMaterial(options) : new THREE.MeshLambertMaterial(options);
  };
  // A mesh whose local y axis runs from a to b (cylinders, capsules and cones are along y).
  function along(geometry, a, b, mat) {
    const mesh = new THREE.Mesh(geometry, mat);
    const d = new THREE.Vector3().subVectors(b, a);
    mesh.position.copy(a).addScaledVector(d, 0.5);
    if (d.lengthSq() > 0)
      mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.clone().normalize());
    return mesh;
  }

  if (scene) {
    for (const f of scene.frames) {
      const origin = new THREE.Group();
      const motion = new THREE.Group();
      origin.add(motion);
      if (f.origin_position) origin.position.copy(v3(f.origin_position));
      if (f.origin_quaternion) {
        const q = f.origin_quaternion;
        origin.quaternion.set(q[0], q[1], q[2], q[3]);
      }
      const parent = f.parent >= 0 ? frames[f.parent].motion : world;
      parent.add(origin);
      frames.push({origin, motion, joint: f.joint || {type: "fixed"}});
    }
    const frameObject = (i) => (i >= 0 ? frames[i].motion : world);
    for (const s of scene.shapes || []) {
      const mat = material(s.colour, s.opacity);
      let mesh;
      if (s.type === "box") {
        mesh = new THREE.Mesh(new THREE.BoxGeometry(s.size[0], s.size[1], s.size[2]), mat);
        if (s.center) mesh.position.copy(v3(s.center));
      } else if (s.type === "sphere") {
        mesh = new THREE.Mesh(new THREE.SphereGeometry(s.radius, 24, 16), mat);
        if (s.center) mesh.position.copy(v3(s.center));
      } else if (s.type === "cylinder" || s.type === "capsule") {
        const a = v3(s.from), b = v3(s.to);
        const length = a.distanceTo(b);
        const geometry = s.type === "cylinder"
                             ? new THREE.CylinderGeometry(s.radius, s.radius, length, 20)
                             : new THREE.CapsuleGeometry(s.radius, length, 6, 14);
        mesh = along(geometry, a, b, mat);
      } else {
        throw new Error("scene: unknown shape type '" + s.type + "'");
      }
      frameObject(s.frame).add(mesh);
      if (s.control >= 0) highlighted.push({mesh, control: s.control, base: mat.color.clone()});
    }
    for (const e of scene.effectors || []) {
      const group = new THREE.Group();
      group.position.copy(v3(e.position));
      group.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), v3(e.direction).normalize());
      frameObject(e.frame).add(group);
      // max 0: scale by the largest |u| of that control in the run.
      let max = e.max;
      if (!(max > 0)) {
        max = 0;
        for (let k = 0; k < N; ++k)
          if (hasControl(k)) max = Math.max(max, Math.abs(control(k, e.control)));
        max = max || 1;
      }
      const item = {group, kind: e.type, control: e.control, max, length: e.length};
      if (e.type === "plume") {
        // Exhaust leaves against the push: a cone from the nozzle along -direction.
        const cone = new THREE.Mesh(new THREE.ConeGeometry(e.radius, 1, 16, 1, true),
                                    material("#ff7a00", 0.85, true));
        cone.geometry.translate(0, -0.5, 0);
        group.add(cone);
        item.mesh = cone;
      } else if (e.type === "rotor") {
        const disc = new THREE.Mesh(new THREE.CylinderGeometry(e.radius, e.radius, 0.01, 32),
                                    material("#1f6feb", 0.6));
        group.add(disc);
        // The thrust: a rod along the push, as long as the thrust is large.
        const arrow = new THREE.Mesh(new THREE.CylinderGeometry(0.08 * e.radius, 0.08 * e.radius, 1, 8),
                                     material("#1f6feb", 1, true));
        arrow.geometry.translate(0, 0.5, 0);
        group.add(arrow);
        item.mesh = disc;
        item.arrow = arrow;
      } else if (e.type === "arrow") {
        const shaft = new THREE.Mesh(new THREE.CylinderGeometry(e.radius, e.radius, 1, 10),
                                     material("#d62728", 1, true));
        shaft.geometry.translate(0, 0.5, 0);
        const head = new THREE.Mesh(new THREE.ConeGeometry(2.5 * e.radius, 6 * e.radius, 12),
                                    material("#d62728", 1, true));
        group.add(shaft);
        group.add(head);
        item.mesh = shaft;
        item.head = head;
      } else {
        throw new Error("scene: unknown effector type '" + e.type + "'");
      }
      effectors.push(item);
    }
    for (const m of scene.markers || []) {
      const mesh = new THREE.Mesh(new THREE.SphereGeometry(m.radius, 20, 14),
                                  material(m.colour || "#2ca02c", 0.7));
      mesh.position.copy(v3(m.position));
      frameObject(m.frame === undefined ? -1 : m.frame).add(mesh);
    }
    for (const p of scene.paths || []) {
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.Float32BufferAttribute(p.points.flat(), 3));
      world.add(new THREE.Line(g, new THREE.LineBasicMaterial({color: p.colour || "#7f7f7f"})));
    }
    if (scene.grid !== false) {
      const grid = new THREE.GridHelper(scene.grid_size || 10, 20, 0xb8bec9, 0xd9dde3);
      grid.rotation.x = Math.PI / 2;  // GridHelper lies in x-z; our worlds are z-up
      if (scene.grid_height !== undefined) grid.position.z = scene.grid_height;
      world.add(grid);
    }
  } else {
    el("div", "noscene", view3d,
       "This run folder has no scene.json (see docs/viewer.md): the controls are plotted below.");
  }

  // Moves every frame to knot k's states.
  const axisOf = (j) => new THREE.Vector3(j.axis[0], j.axis[1], j.axis[2]).normalize();
  function poseFrames(k) {
    for (const f of frames) {
      const j = f.joint, s = j.states || [], m = f.motion;
      const q = (i) => state(k, s[i]) * (j.scale === undefined ? 1 : j.scale) +
                       (j.offset === undefined ? 0 : j.offset);
      if (j.type === "revolute") m.quaternion.setFromAxisAngle(axisOf(j), q(0));
      else if (j.type === "prismatic") m.position.copy(axisOf(j).multiplyScalar(q(0)));
      else if (j.type === "planar") {
        m.position.set(state(k, s[0]), state(k, s[1]), 0);
        m.quaternion.setFromAxisAngle(new THREE.Vector3(0, 0, 1), state(k, s[2]));
      } else if (j.type === "floating_rpy") {
        m.position.set(state(k, s[0]), state(k, s[1]), state(k, s[2]));
        // URDF's fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll), three.js's 'ZYX'.
        m.quaternion.setFromEuler(new THREE.Euler(state(k, s[3]), state(k, s[4]),
                                                  state(k, s[5]), "ZYX"));
      } else if (j.type === "floating_quaternion") {
        m.position.set(state(k, s[0]), state(k, s[1]), state(k, s[2]));
        m.quaternion.set(state(k, s[3]), state(k, s[4]), state(k, s[5]), state(k, s[6]));
        m.quaternion.normalize();
      }
    }
  }
  // Knot k: the frames, and everything the controls drive (effectors, highlights, legend).
  function pose(k) {
    poseFrames(k);
    const uk = Math.min(k, N - 1);
    const live = hasControl(uk) ? uk : uk - 1;  // the last knot has no control: keep the last
    for (const e of effectors) {
      const u = live >= 0 ? control(live, e.control) : 0;
      const size = Number.isFinite(u) ? u / e.max : 0;
      // Off (the summary's zero rule, as the legend): nothing drawn.
      const off = live < 0 || isZero(live, e.control) || !(size !== 0);
      if (e.kind === "plume") {
        e.mesh.visible = !off && size > 0;
        // Thinner as well as shorter at low thrust, so that a weak plume stays a plume.
        const width = Math.min(1, 0.35 + Math.sqrt(Math.abs(size)));
        e.mesh.scale.set(width, Math.max(size, 1e-6) * e.length, width);
      } else if (e.kind === "rotor") {
        e.mesh.material.opacity = 0.2 + 0.7 * Math.min(1, Math.abs(size));
        e.arrow.visible = !off;
        e.arrow.scale.set(1, Math.max(Math.abs(size), 1e-6) * e.length, 1);
      } else if (e.kind === "arrow") {
        e.group.visible = !off;
        const l = Math.max(Math.abs(size), 1e-6) * e.length;
        e.group.scale.set(1, Math.sign(size) || 1, 1);
        e.mesh.scale.set(1, l, 1);
        e.head.position.set(0, l, 0);
      }
    }
    for (const h of highlighted) {
      const now = live >= 0 && !isZero(live, h.control);
      // Moving now: red; moving somewhere in the run: amber; never: its own colour.
      h.mesh.material.color.set(now ? "#e4572e" : usedInRun[h.control] ? "#f2a541" : h.base);
    }
    for (let j = 0; j < NU; ++j) chips[j].classList.toggle("zero", live < 0 || isZero(live, j));
  }

  // The path each traced frame's origin takes over the whole run, drawn once.
  function drawTraces() {
    for (const i of (scene && scene.traces) || []) {
      const points = [];
      const step = Math.max(1, Math.floor(N / 2000));
      for (let k = 0; k < N; k += step) {
        poseFrames(k);
        points.push(...frames[i].motion.getWorldPosition(new THREE.Vector3()).toArray());
      }
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.Float32BufferAttribute(points, 3));
      world.add(new THREE.Line(g, new THREE.LineBasicMaterial({color: "#4b6bfb"})));
    }
  }

  // The camera frames everything the moving bodies visit (their shapes, at up to 60 knots).
  function fitCamera() {
    const box = new THREE.Box3();
    const step = Math.max(1, Math.floor(N / 60));
    const roots = frames.filter((f) => f.origin.parent === world).map((f) => f.origin);
    const add = (k) => {
      poseFrames(k);
      world.updateMatrixWorld(true);
      for (const r of roots) box.expandByObject(r);
    };
    for (let k = 0; k < N; k += step) add(k);
    add(N - 1);
    if (scene) for (const m of scene.markers || []) if (!(m.frame >= 0)) box.expandByPoint(v3(m.position));
    if (box.isEmpty()) box.set(new THREE.Vector3(-1, -1, -1), new THREE.Vector3(1, 1, 1));
    const centre = box.getCenter(new THREE.Vector3());
    const size = Math.max(box.getSize(new THREE.Vector3()).length(), (scene && scene.min_view) || 1);
    const dir = v3((scene && scene.view_direction) || [0.6, -1, 0.45]).normalize();
    camera.position.copy(centre).addScaledVector(dir, 1.25 * size);
    camera.near = size / 200;
    camera.far = size * 50;
    camera.updateProjectionMatrix();
    controls.target.copy(centre);
    controls.update();
  }

  // ---- the control plots: one row per control, bounds dashed, zero band shaded ----
  let plotImage = null;
  const margin = {left: 86, right: 10};  // left: set to the longest name when drawn
  const rowH = NU <= 4 ? 64 : NU <= 12 ? 34 : 24;
  // The plots' size first (it sets the 3-D view's), their lines after the first frame.
  function sizePlots() {
    const width = plotBox.clientWidth || 800;
    const height = Math.max(1, NU) * rowH + 16;
    const ratio = window.devicePixelRatio || 1;
    plot.width = width * ratio;
    plot.height = height * ratio;
    plot.style.width = width + "px";
    plot.style.height = height + "px";
  }
  function drawPlots() {
    const width = plotBox.clientWidth || 800;
    const height = Math.max(1, NU) * rowH + 16;
    const ratio = window.devicePixelRatio || 1;
    const g = plot.getContext("2d");
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    g.fillStyle = "#ffffff";
    g.fillRect(0, 0, width, height);
    g.font = "11px sans-serif";
    let longest = 0;
    for (let j = 0; j < NU; ++j) longest = Math.max(longest, g.measureText(nameOf(j)).width);
    margin.left = Math.min(Math.max(60, longest + 10), width / 3);
    const x0 = margin.left, x1 = width - margin.right;
    const xOf = (k) => x0 + (x1 - x0) * (N > 1 ? k / (N - 1) : 0);
    for (let j = 0; j < NU; ++j) {
      const top = j * rowH + 4, bottom = top + rowH - 6;
      let lo = Infinity, hi = -Infinity;
      for (let k = 0; k < N; ++k)
        if (hasControl(k)) {
          lo = Math.min(lo, control(k, j));
          hi = Math.max(hi, control(k, j));
        }
      // The axis holds the controls and the bounds they come near; a bound far outside (|u| <= 10
      // for controls of 0.7) would flatten the line: it is named in the label instead.
      const span = Math.max(hi - lo, beta(j), 1e-12);
      const offScale = [];
      for (const bound of [umin(j), umax(j)]) {
        if (!Number.isFinite(bound)) continue;
        if (bound >= lo - span && bound <= hi + span) {
          lo = Math.min(lo, bound);
          hi = Math.max(hi, bound);
        } else {
          offScale.push(bound);
        }
      }
      if (!(hi > lo)) {
        lo = (Number.isFinite(lo) ? lo : 0) - 1;
        hi = lo + 2;
      }
      // A control that stays inside its zero band: the band takes half the row, not all of it.
      if (hi - lo < 4 * beta(j)) {
        const mid = 0.5 * (lo + hi);
        lo = mid - 2 * beta(j);
        hi = mid + 2 * beta(j);
      }
      const yOf = (u) => bottom - (bottom - top) * (u - lo) / (hi - lo);
      // The zero band, at least 2 px tall so that a beta of 1e-3 on a +-10 axis shows.
      const b = beta(j), r = ref(j);
      let bandTop = yOf(r + b), bandBottom = yOf(r - b);
      if (bandBottom - bandTop < 2) {
        const mid = 0.5 * (bandTop + bandBottom);
        bandTop = mid - 1;
        bandBottom = mid + 1;
      }
      g.fillStyle = "rgba(44,160,44,0.22)";
      bandTop = Math.max(bandTop, top);
      bandBottom = Math.min(bandBottom, bottom);
      if (bandBottom > bandTop) g.fillRect(x0, bandTop, x1 - x0, bandBottom - bandTop);
      g.strokeStyle = "#c4c9d1";
      g.setLineDash([4, 3]);
      for (const bound of [umin(j), umax(j)])
        if (Number.isFinite(bound) && !offScale.includes(bound)) {
          g.beginPath();
          g.moveTo(x0, yOf(bound));
          g.lineTo(x1, yOf(bound));
          g.stroke();
        }
      g.setLineDash([]);
      g.strokeStyle = colourOf(j);
      g.lineWidth = 1.3;
      g.beginPath();
      let started = false;
      for (let k = 0; k < N; ++k) {
        if (!hasControl(k)) continue;
        const y = yOf(control(k, j));
        if (started) g.lineTo(xOf(k), y);
        else g.moveTo(xOf(k), y);
        started = true;
      }
      g.stroke();
      g.fillStyle = usedInRun[j] ? "#222" : "#9aa1ad";
      g.fillText(nameOf(j), 4, top + Math.min(rowH / 2 + 4, 14));
      if (offScale.length) {
        g.fillStyle = "#8a8f98";
        const symmetric = offScale.length === 2 && offScale[0] === -offScale[1];
        const note = (symmetric ? "|u| <= " + fmt(offScale[1], 3)
                                : "bound " + offScale.map((v) => fmt(v, 3)).join(", ")) +
                     " (off scale)";
        g.fillText(note, x1 - g.measureText(note).width - 2, top + 10);
      }
    }
    g.fillStyle = "#666";
    g.fillText("t = " + fmt(T[0], 3) + " s", x0, height - 2);
    const end = "t = " + fmt(T[N - 1], 4) + " s";
    g.fillText(end, x1 - g.measureText(end).width, height - 2);
    plotImage = g.getImageData(0, 0, plot.width, plot.height);
    plot.xOf = xOf;
  }
  function markPlot(k) {
    if (!plotImage) return;
    const g = plot.getContext("2d");
    g.putImageData(plotImage, 0, 0);
    g.strokeStyle = "#111";
    g.lineWidth = 1;
    g.beginPath();
    g.moveTo(plot.xOf(k), 0);
    g.lineTo(plot.xOf(k), plot.height);
    g.stroke();
  }
  function knotAtPlotX(clientX) {
    const r = plot.getBoundingClientRect();
    const f = (clientX - r.left - margin.left) / (r.width - margin.left - margin.right);
    return Math.round(Math.min(1, Math.max(0, f)) * (N - 1));
  }

  // ---- playing ----
  let knot = 0, playing = false, playTime = 0, lastNow = 0;
  function show(k) {
    knot = Math.min(N - 1, Math.max(0, k));
    slider.value = knot;
    pose(knot);
    markPlot(knot);
    clock.textContent = "t = " + fmt(T[knot], 4) + " s   knot " + knot + " / " + (N - 1);
    renderer.render(world, camera);
  }
  function frame(now) {
    if (playing) {
      playTime += (now - lastNow) / 1000 * Number(speed.value);
      lastNow = now;
      let k = knot;
      while (k < N - 1 && T[k + 1] - T[0] <= playTime) ++k;
      if (k >= N - 1) {
        playing = false;
        playButton.textContent = "play";
      }
      show(k);
    }
    requestAnimationFrame(frame);
  }
  playButton.onclick = () => {
    playing = !playing;
    if (playing && knot >= N - 1) knot = 0;
    playTime = T[knot] - T[0];
    lastNow = performance.now();
    playButton.textContent = playing ? "pause" : "play";
  };
  slider.oninput = () => {
    playing = false;
    playButton.textContent = "play";
    show(Number(slider.value));
  };
  let dragging = false;
  plot.onpointerdown = (e) => {
    dragging = true;
    playing = false;
    playButton.textContent = "play";
    show(knotAtPlotX(e.clientX));
  };
  plot.onpointermove = (e) => dragging && show(knotAtPlotX(e.clientX));
  window.addEventListener("pointerup", () => (dragging = false));
  window.addEventListener("keydown", (e) => {
    if (e.key === " ") playButton.onclick();
    else if (e.key === "ArrowRight") show(knot + 1);
    else if (e.key === "ArrowLeft") show(knot - 1);
  });

  function resize() {
    sizePlots();
    const w = view3d.clientWidth || 800, h = view3d.clientHeight || 480;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = w + "px";
    renderer.domElement.style.height = h + "px";
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    if (plotImage) {
      drawPlots();
      show(knot);
    }
  }
  window.addEventListener("resize", resize);

  const params = new URLSearchParams(location.hash.slice(1));
  drawTraces();
  fitCamera();
  resize();
  show(params.has("knot") ? Number(params.get("knot")) : 0);
  renderer.getContext().finish();
  // Since the navigation started: what a person waits for after opening the file.
  const firstFrameMs = performance.now();
  setTimeout(() => {
    controls.addEventListener("change", () => renderer.render(world, camera));
    drawPlots();
    show(knot);
    requestAnimationFrame(frame);
    if (params.has("selftest"))
      selfTest(params.get("selftest").split(",").map(Number),
               (params.get("probe") || "").split(",").filter((s) => s).map(Number));
  }, 0);

  // Renders each asked knot, reads the canvas back and reports what a test needs to know.
  function selfTest(knots, probes) {
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const bg = [0xf4, 0xf5, 0xf7];
    const shots = knots.map((k) => {
      show(k);
      const px = new Uint8Array(w * h * 4);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
      return px;
    });
    const hueOf = (r, g, b) => {
      const mx = Math.max(r, g, b), mn = Math.min(r, g, b);
      if (mx - mn < 40) return -1;  // grey: no hue
      let hh;
      if (mx === r) hh = ((g - b) / (mx - mn)) % 6;
      else if (mx === g) hh = (b - r) / (mx - mn) + 2;
      else hh = (r - g) / (mx - mn) + 4;
      return (hh * 60 + 360) % 360;
    };
    const report = {errors, first_frame_ms: firstFrameMs, knots, width: w, height: h, shots: []};
    for (const px of shots) {
      let filled = 0;
      const counts = probes.map(() => ({pixels: 0, x: 0, y: 0}));
      for (let i = 0, p = 0; i < px.length; i += 4, ++p) {
        const r = px[i], g = px[i + 1], b = px[i + 2];
        if (Math.abs(r - bg[0]) + Math.abs(g - bg[1]) + Math.abs(b - bg[2]) > 24) ++filled;
        const hh = hueOf(r, g, b);
        if (hh < 0) continue;
        probes.forEach((probe, n) => {
          const d = Math.abs(((hh - probe + 540) % 360) - 180);
          if (d <= 12) {
            counts[n].pixels++;
            counts[n].x += p % w;
            counts[n].y += h - 1 - Math.floor(p / w);  // rows from the top, as on screen
          }
        });
      }
      report.shots.push({
        filled: filled / (w * h),
        probes: counts.map((c) => ({pixels: c.pixels, x: c.pixels ? c.x / c.pixels : null,
                                    y: c.pixels ? c.y / c.pixels : null}))});
    }
    if (shots.length >= 2) {
      let differ = 0;
      const a = shots[0], b = shots[1];
      for (let i = 0; i < a.length; i += 4)
        if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 24)
          ++differ;
      report.differ = differ / (w * h);
    }
    el("pre", "", document.body, JSON.stringify(report)).id = "jetddp-selftest";
  }
})();
