// The trainer's page: steps the WebAssembly core (web_trainer.cpp) in real
// time (the model's time follows performance.now(), whole steps, never
// ahead of the wall clock), turns the keys into commands, draws the ground
// track, the canopy and payload, and the readouts, and asks for a landing
// prediction twice a second. window.trainer is what the browser test reads.
'use strict';

(async () => {
  const status = document.getElementById('status');
  const core = await createTrainerCore();
  const call = (name, ret, args) => core.cwrap(name, ret, args);
  const init = call('trainer_init', 'number', []);
  const step = call('trainer_step', 'number', ['number']);
  const command = call('trainer_command', 'number', ['number', 'number']);
  const predict = call('trainer_predict', 'number', []);
  const viewPointer = call('trainer_view', 'number', [])();
  const viewSize = call('trainer_view_size', 'number', [])();
  const channelCount = call('trainer_channels', 'number', [])();
  const channelName = call('trainer_channel_name', 'string', ['number']);
  const h = call('trainer_step_s', 'number', [])();
  const payloadDistance = call('trainer_payload_distance_m', 'number', [])();
  const canopyDiameter = call('trainer_canopy_diameter_m', 'number', [])();
  const view = () => core.HEAPF64.subarray(viewPointer >> 3, (viewPointer >> 3) + viewSize);
  // The view's layout (web_trainer.cpp): t, then u v w p q r theta phi psi x1 y1 z1, ...
  const T = 0, X1 = 10, Y1 = 11, Z1 = 12, THETA = 7, PHI = 8, PSI = 9;
  const ATTITUDE = 13, EARTH_V = 16, HEIGHT = 19, POSITIONS = 20, LANDING = 24;

  const deg = (x) => (x * 180) / Math.PI;
  const maxStepsPerFrame = Math.round(1 / h); // behind by more than 1 s: counted as a lag

  const trainer = {
    ready: false,
    steps: 0,
    lags: 0,
    landed: false,
    failed: 0,
    track: [],
    commands: new Array(channelCount).fill(0),
    simTime: () => view()[T],
    state: () => Array.from(view()),
  };
  window.trainer = trainer;

  // Keys to commands: channel 0 slip x, 1 slip y, 2 turn (the case's order).
  const keys = new Set();
  const keyChannels = [
    ['ArrowUp', 'ArrowDown', 0],
    ['ArrowRight', 'ArrowLeft', 1],
    ['KeyD', 'KeyA', 2],
  ];
  function applyKeys() {
    for (const [plus, minus, channel] of keyChannels) {
      if (channel >= channelCount) continue;
      const c = (keys.has(plus) ? 1 : 0) - (keys.has(minus) ? 1 : 0);
      if (c !== trainer.commands[channel]) {
        trainer.commands[channel] = c;
        command(channel, c);
      }
    }
  }
  window.addEventListener('keydown', (e) => {
    if (e.code === 'KeyR') return start();
    keys.add(e.code);
    applyKeys();
    if (e.code.startsWith('Arrow')) e.preventDefault();
  });
  window.addEventListener('keyup', (e) => {
    keys.delete(e.code);
    applyKeys();
  });

  // The channels' command and position bars.
  const channelsDiv = document.getElementById('channels');
  const bars = [];
  for (let i = 0; i < channelCount; ++i) {
    const row = document.createElement('div');
    row.innerHTML = `${channelName(i)} <span class="bar"><span></span></span>`;
    channelsDiv.appendChild(row);
    bars.push(row.querySelector('.bar span'));
  }

  let startWall = null;
  let lastPrediction = -1;
  function start() {
    const s = init();
    if (s !== 0) {
      status.textContent = `the core refused the case (status ${s})`;
      return;
    }
    trainer.steps = 0;
    trainer.lags = 0;
    trainer.landed = false;
    trainer.track = [];
    trainer.commands.fill(0);
    keys.clear();
    startWall = null;
    lastPrediction = -1;
    predict();
    status.textContent = 'flying';
  }

  function frame(now) {
    if (startWall === null) startWall = now;
    const wall = (now - startWall) / 1000;
    trainer.wallTime = wall;
    if (!trainer.landed) {
      let due = Math.floor(wall / h + 1e-9) - trainer.steps;
      if (due > maxStepsPerFrame) {
        trainer.lags += 1;
        trainer.steps += due - maxStepsPerFrame; // the lost time is not made up
        due = maxStepsPerFrame;
      }
      if (due > 0) {
        const s = step(due);
        if (s !== 0) {
          trainer.failed = s;
          status.textContent = `a step failed (status ${s})`;
        }
        trainer.steps += due;
      }
      const v = view();
      const last = trainer.track[trainer.track.length - 1];
      if (!last || v[T] - last[0] >= 0.1) trainer.track.push([v[T], v[X1], v[Y1], v[HEIGHT], v[PSI]]);
      if (v[HEIGHT] <= 0) {
        trainer.landed = true;
        status.textContent = `landed at ${v[X1].toFixed(1)} m north, ${v[Y1].toFixed(1)} m east`;
      } else if (wall - lastPrediction >= 0.5) {
        predict();
        lastPrediction = wall;
      }
    }
    draw();
    requestAnimationFrame(frame);
  }

  const plan = document.getElementById('plan').getContext('2d');
  const side = document.getElementById('side').getContext('2d');
  const text = (id, s) => { document.getElementById(id).textContent = s; };

  function draw() {
    const v = view();
    // Plan view: north up, east right, fitted to the track and the prediction.
    let extent = 100;
    for (const p of trainer.track) extent = Math.max(extent, Math.abs(p[1]), Math.abs(p[2]));
    if (Number.isFinite(v[LANDING])) {
      extent = Math.max(extent, Math.abs(v[LANDING]), Math.abs(v[LANDING + 1]));
    }
    extent *= 1.15;
    const W = plan.canvas.width, H = plan.canvas.height;
    const scale = (W / 2) / extent;
    const px = (east) => W / 2 + east * scale, py = (north) => H / 2 - north * scale;
    plan.clearRect(0, 0, W, H);
    plan.strokeStyle = '#e4e4e4';
    const grid = Math.pow(10, Math.floor(Math.log10(extent)));
    for (let g = -Math.floor(extent / grid) * grid; g <= extent; g += grid) {
      plan.beginPath(); plan.moveTo(px(g), 0); plan.lineTo(px(g), H); plan.stroke();
      plan.beginPath(); plan.moveTo(0, py(g)); plan.lineTo(W, py(g)); plan.stroke();
    }
    plan.fillStyle = '#555';
    plan.fillText(`grid ${grid} m; N up`, 8, 16);
    plan.fillText('release', px(0) + 6, py(0) - 6);
    plan.beginPath(); plan.arc(px(0), py(0), 3, 0, 2 * Math.PI); plan.fill();
    plan.strokeStyle = '#36c';
    plan.lineWidth = 2;
    plan.beginPath();
    trainer.track.forEach((p, i) => (i ? plan.lineTo(px(p[2]), py(p[1])) : plan.moveTo(px(p[2]), py(p[1]))));
    plan.stroke();
    plan.lineWidth = 1;
    // The canopy and its heading (body x).
    const cx = px(v[Y1]), cy = py(v[X1]);
    plan.fillStyle = '#36c';
    plan.beginPath(); plan.arc(cx, cy, 5, 0, 2 * Math.PI); plan.fill();
    plan.beginPath(); plan.moveTo(cx, cy);
    plan.lineTo(cx + 18 * Math.sin(v[PSI]), cy - 18 * Math.cos(v[PSI])); plan.stroke();
    if (Number.isFinite(v[LANDING])) {
      const lx = px(v[LANDING + 1]), ly = py(v[LANDING]);
      plan.strokeStyle = '#c33';
      plan.lineWidth = 2;
      plan.beginPath(); plan.moveTo(lx - 7, ly - 7); plan.lineTo(lx + 7, ly + 7);
      plan.moveTo(lx - 7, ly + 7); plan.lineTo(lx + 7, ly - 7); plan.stroke();
      plan.lineWidth = 1;
      plan.fillStyle = '#c33';
      plan.fillText('predicted landing', lx + 9, ly + 4);
    }

    // Canopy and payload from the south (east right, down down) and from
    // the east (north left ... right is south: we look west), body z the
    // symmetry axis toward the payload.
    const th = v[THETA], ph = v[PHI], ps = v[PSI];
    const zAxis = [ // body z in Earth axes (north, east, down)
      Math.cos(ps) * Math.sin(th) * Math.cos(ph) + Math.sin(ps) * Math.sin(ph),
      Math.sin(ps) * Math.sin(th) * Math.cos(ph) - Math.cos(ps) * Math.sin(ph),
      Math.cos(th) * Math.cos(ph),
    ];
    const SW = side.canvas.width, SH = side.canvas.height;
    side.clearRect(0, 0, SW, SH);
    const s2 = (SH * 0.62) / (payloadDistance + canopyDiameter / 2);
    const panel = (x0, horizontal, title) => {
      const ox = x0 + SW / 4, oy = SH * 0.3;
      const ax = zAxis[horizontal] * s2, ay = zAxis[2] * s2;
      const norm = Math.hypot(ax, ay) || 1;
      const nx = -ay / norm, ny = ax / norm; // across the axis, in the picture
      const r = (canopyDiameter / 2) * s2;
      side.fillStyle = '#555';
      side.fillText(title, x0 + 6, 14);
      // Canopy: a dome across the axis, bulging away from the payload.
      side.fillStyle = '#f2b134';
      side.beginPath();
      side.moveTo(ox + nx * r, oy + ny * r);
      side.quadraticCurveTo(ox - (ax / norm) * r * 1.2, oy - (ay / norm) * r * 1.2, ox - nx * r, oy - ny * r);
      side.closePath();
      side.fill();
      // Lines and payload.
      const bx = ox + ax * payloadDistance, by = oy + ay * payloadDistance;
      side.strokeStyle = '#777';
      side.beginPath();
      side.moveTo(ox + nx * r, oy + ny * r); side.lineTo(bx, by);
      side.moveTo(ox - nx * r, oy - ny * r); side.lineTo(bx, by); side.stroke();
      side.fillStyle = '#333';
      side.fillRect(bx - 5, by - 5, 10, 10);
    };
    panel(0, 1, 'from the south (east right)');
    panel(SW / 2, 0, 'from the east (north right)');

    text('t', `${v[T].toFixed(2)} s`);
    text('height', `${v[HEIGHT].toFixed(1)} m`);
    text('descent', `${v[EARTH_V + 2].toFixed(2)} m/s`);
    const ground = Math.hypot(v[EARTH_V], v[EARTH_V + 1]);
    const track = (deg(Math.atan2(v[EARTH_V + 1], v[EARTH_V])) + 360) % 360;
    text('track', `${ground.toFixed(2)} m/s, ${track.toFixed(0)} deg`);
    text('attitude', `${deg(v[ATTITUDE]).toFixed(2)} deg`);
    text('euler', `${deg(th).toFixed(1)}, ${deg(ph).toFixed(1)}, ${deg(ps).toFixed(1)} deg`);
    text('landing', Number.isFinite(v[LANDING])
      ? `${v[LANDING].toFixed(1)} m, ${v[LANDING + 1].toFixed(1)} m` : '');
    text('togo', Number.isFinite(v[LANDING + 2]) ? `${v[LANDING + 2].toFixed(1)} s` : '');
    for (let i = 0; i < channelCount; ++i) {
      const a = v[POSITIONS + i];
      const bar = bars[i];
      bar.style.left = `${50 + Math.min(0, a) * 50}%`;
      bar.style.width = `${Math.abs(a) * 50}%`;
    }
  }

  start();
  trainer.ready = true;
  requestAnimationFrame(frame);
})();
