#include "reports/replay_viewer.h"

namespace locobench::reports {

const char kReportStyle[] = R"css(
body { font: 14px/1.45 system-ui, sans-serif; margin: 0 auto; max-width: 1280px; padding: 0 16px 48px; color: #222; }
nav { position: sticky; top: 0; background: #fff; padding: 8px 0; border-bottom: 1px solid #ddd; z-index: 1; }
nav a { margin-right: 16px; }
section, article, #replay { scroll-margin-top: 48px; }  /* clear of the sticky nav when scrolled to */
table { border-collapse: collapse; margin: 8px 0 16px; font-size: 13px; }
th, td { border: 1px solid #ccc; padding: 3px 6px; text-align: left; vertical-align: top; white-space: nowrap; }
th { background: #f2f2f2; }
td.num, th.num { text-align: right; }
code { font-size: 12px; }
img.plot { max-width: 100%; border: 1px solid #ddd; margin: 4px 0; }
.plots { display: flex; flex-wrap: wrap; gap: 8px; }
.plots img { max-width: 620px; }
#replay .controls { display: flex; gap: 8px; align-items: center; margin: 8px 0; }
#replay input[type=range] { flex: 1; }
#replay-canvas { width: 100%; max-width: 1280px; }
#replay-canvas canvas { display: block; }
.note { color: #955; }
article.episode { border-top: 1px solid #ccc; margin-top: 24px; }
)css";

const char kReplayViewerScript[] = R"js(
(function () {
  'use strict';
  const view = document.getElementById('replay');
  const dataElement = document.getElementById('replay-data');
  if (!view || !dataElement) return;
  const status = document.getElementById('replay-status');
  function fail(message) {
    status.textContent = message;
    view.dataset.error = message;
  }
  if (typeof THREE === 'undefined') return fail('three.js is not in this page: no replay.');
  const data = JSON.parse(dataElement.textContent);
  if (data.episodes.length === 0) return fail('No traced episode has a replay.');

  if (typeof DecompressionStream === 'undefined') return fail('This browser cannot inflate the replay data.');
  // An array of the replay data: base64 of deflated little-endian bytes (reports/replay_data.h).
  async function unpack(base64, Type) {
    const text = atob(base64);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
    return new Type(await new Response(stream).arrayBuffer());
  }

  const box = document.getElementById('replay-canvas');
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true });
  } catch (error) {
    return fail('This browser cannot draw WebGL: ' + error.message);
  }
  const width = box.clientWidth || 960;
  const height = Math.round(width * 9 / 16);
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(width, height);
  box.appendChild(renderer.domElement);

  // World frame W as the benchmark's: z up, metres.
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdfe7ef);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x556677, 0.75));
  const sun = new THREE.DirectionalLight(0xffffff, 0.55);
  sun.position.set(2, -3, 6);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(40, width / height, 0.05, 400);
  camera.up.set(0, 0, 1);
  const controls = THREE.OrbitControls ? new THREE.OrbitControls(camera, renderer.domElement) : null;
  const target = new THREE.Vector3();
  function render() { renderer.render(scene, camera); }
  if (controls) controls.addEventListener('change', render);

  // The robot's colour is one the terrain's ramp never takes, so that it stands out (and a test can find it).
  const robotMaterial = new THREE.MeshPhongMaterial({ color: 0xff6a00, flatShading: true, side: THREE.DoubleSide });
  const robots = {};  // name → promise of its group: one child group per link, in link order
  function robotGroup(name) {
    if (robots[name]) return robots[name];
    return (robots[name] = (async function () {
      const robot = data.robots[name];
      const group = new THREE.Group();
      const links = robot.links.map(function () { const g = new THREE.Group(); group.add(g); return g; });
      for (const part of robot.parts) {
        const geometry = new THREE.BufferGeometry();
        geometry.setAttribute('position', new THREE.BufferAttribute(await unpack(part.vertices, Float32Array), 3));
        geometry.setIndex(new THREE.BufferAttribute(await unpack(part.triangles, Uint32Array), 1));
        links[part.link].add(new THREE.Mesh(geometry, robotMaterial));
      }
      group.visible = false;
      scene.add(group);
      return group;
    })());
  }

  let flat = null;
  async function flatGround() {
    if (flat) return flat;
    flat = new THREE.Group();
    // The plane is pushed back in depth so that the grid on it wins everywhere (SwiftShader's depth buffer is coarse).
    flat.add(new THREE.Mesh(new THREE.PlaneBufferGeometry(80, 80), new THREE.MeshLambertMaterial(
        { color: 0x9aa6b0, polygonOffset: true, polygonOffsetFactor: 2, polygonOffsetUnits: 2 })));
    const grid = new THREE.GridHelper(80, 80, 0x56616b, 0x7d8993);
    grid.rotation.x = Math.PI / 2;  // GridHelper lies in x-z; the ground is x-y
    grid.position.z = 0.002;
    flat.add(grid);
    flat.visible = false;
    scene.add(flat);
    return flat;
  }

  const terrains = [];  // promises of the meshes
  function terrainMesh(index) {
    if (!terrains[index]) terrains[index] = makeTerrain(data.terrains[index]);
    return terrains[index];
  }
  async function makeTerrain(t) {
    const h = await unpack(t.heights, Float32Array);
    let lo = Infinity, hi = -Infinity;
    h.forEach(function (z) { if (isFinite(z)) { lo = Math.min(lo, z); hi = Math.max(hi, z); } });
    const span = hi > lo ? hi - lo : 1;
    const position = new Float32Array(t.nx * t.ny * 3);
    const colour = new Float32Array(t.nx * t.ny * 3);
    for (let iy = 0; iy < t.ny; ++iy) {
      for (let ix = 0; ix < t.nx; ++ix) {
        const k = iy * t.nx + ix;
        const z = isFinite(h[k]) ? h[k] : lo;
        const s = (z - lo) / span;  // blue-grey (low) to pale green-grey (high)
        position.set([t.x0_m + ix * t.cell_m, t.y0_m + iy * t.cell_m, z], 3 * k);
        colour.set([0.28 + 0.5 * s, 0.38 + 0.45 * s, 0.52 + 0.22 * s], 3 * k);
      }
    }
    const index3 = new Uint32Array((t.nx - 1) * (t.ny - 1) * 6);
    let n = 0;
    for (let iy = 0; iy + 1 < t.ny; ++iy) {
      for (let ix = 0; ix + 1 < t.nx; ++ix) {
        const a = iy * t.nx + ix, b = a + 1, c = a + t.nx + 1, d = a + t.nx;
        index3.set([a, b, c, a, c, d], n);
        n += 6;
      }
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(position, 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(colour, 3));
    geometry.setIndex(new THREE.BufferAttribute(index3, 1));
    geometry.computeVertexNormals();
    const mesh = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({ vertexColors: THREE.VertexColors }));
    mesh.visible = false;
    scene.add(mesh);
    return mesh;
  }

  // Link poses as float32 [p_WL, quaternion xyzw] per frame and link, from the stored frame differences.
  const poses = [];
  function posesOf(index) {
    if (!poses[index]) poses[index] = unpack(data.episodes[index].frames.poses, Int16Array).then(function (d) {
      const f = data.episodes[index].frames, n = 7 * f.num_links, out = new Float32Array(d.length);
      const value = new Float64Array(n);
      for (let i = 0; i < d.length; ++i) {
        const c = i % n, a = c % 7;
        if (a < 3) {
          value[c] += d[i];
          out[i] = f.origin_m[a] + value[c] / 1000;
        } else {
          value[c] = ((value[c] + d[i] + 32768) % 65536 + 65536) % 65536 - 32768;
          out[i] = value[c] / 32767;
        }
      }
      return out;
    });
    return poses[index];
  }

  const select = document.getElementById('replay-episode');
  const slider = document.getElementById('replay-time');
  const playButton = document.getElementById('replay-play');
  const clock = document.getElementById('replay-clock');
  let current = null;  // { index, frames, poses, links, shown: [robot group, ground] }

  function setFrame(k) {
    const f = current.frames;
    k = Math.max(0, Math.min(f.num_frames - 1, k | 0));
    const p = current.poses;
    for (let l = 0; l < f.num_links; ++l) {
      const o = (k * f.num_links + l) * 7;
      current.links[l].position.set(p[o], p[o + 1], p[o + 2]);
      current.links[l].quaternion.set(p[o + 3], p[o + 4], p[o + 5], p[o + 6]).normalize();
    }
    // The camera follows the base and keeps the viewing direction the user gave it.
    const o = k * f.num_links * 7;
    const base = new THREE.Vector3(p[o], p[o + 1], p[o + 2]);
    camera.position.add(base.clone().sub(target));
    target.copy(base);
    if (controls) { controls.target.copy(target); controls.update(); } else { camera.lookAt(target); }
    const time_s = f.start_time_s + k / f.rate_hz;
    view.dataset.frame = String(k);
    view.dataset.timeS = time_s.toFixed(3);
    view.dataset.basePose = JSON.stringify(Array.from(p.subarray(o, o + 7)).map(function (v) { return +v.toFixed(5); }));
    slider.value = String(k);
    clock.textContent = time_s.toFixed(2) + ' s';
    render();
  }

  async function show(index) {
    const e = data.episodes[index];
    stop();
    const [group, ground, episodePoses] = await Promise.all(
        [robotGroup(e.robot), e.terrain === null ? flatGround() : terrainMesh(e.terrain), posesOf(index)]);
    if (current) current.shown.forEach(function (object) { object.visible = false; });
    group.visible = ground.visible = true;
    current = { index: index, frames: e.frames, poses: episodePoses, links: group.children, shown: [group, ground] };
    // Start behind and to the left of the robot's first pose, at a distance that fits its size.
    const p = current.poses, L = e.frames.num_links;
    let span = 0.2;
    for (let l = 1; l < L; ++l) {
      span = Math.max(span, Math.hypot(p[l * 7] - p[0], p[l * 7 + 1] - p[1], p[l * 7 + 2] - p[2]));
    }
    target.set(p[0], p[1], p[2]);
    camera.position.copy(target).add(new THREE.Vector3(-0.55, -0.7, 0.45).multiplyScalar(5 * span));
    slider.max = String(e.frames.num_frames - 1);
    select.value = String(index);
    view.dataset.episode = String(index);
    setFrame(0);
  }

  let playing = false, playhead = 0, last = 0;
  function stop() { playing = false; playButton.textContent = 'play'; }
  function tick(now) {
    if (!playing) return;
    playhead += (now - last) / 1000 * current.frames.rate_hz;
    last = now;
    if (playhead >= current.frames.num_frames - 1) {
      playhead = current.frames.num_frames - 1;
      stop();
    }
    setFrame(Math.floor(playhead));
    if (playing) requestAnimationFrame(tick);
  }
  playButton.addEventListener('click', function () {
    if (playing || !current) return stop();
    playhead = +slider.value;
    if (playhead >= current.frames.num_frames - 1) playhead = 0;
    playing = true;
    playButton.textContent = 'pause';
    last = performance.now();
    requestAnimationFrame(tick);
  });
  slider.addEventListener('input', function () { stop(); if (current) setFrame(+slider.value); });
  function showOrFail(index) {
    return show(index).catch(function (error) { fail('The replay data cannot be read: ' + error.message); });
  }
  select.addEventListener('change', function () { showOrFail(+select.value); });
  document.querySelectorAll('button[data-replay]').forEach(function (button) {
    button.addEventListener('click', function () {
      showOrFail(+button.dataset.replay);
      view.scrollIntoView();
    });
  });
  window.locobenchReplay = { show: showOrFail, setFrame: setFrame };
  // The page opens on the episode it chose (html_report.cc: a failure, else the hardest success).
  showOrFail(+(view.dataset.first || 0)).then(function () { if (!view.dataset.error) view.dataset.ready = '1'; });
})();
)js";

}  // namespace locobench::reports
