// The 3D replay of a run (slinky_mj/viz/replay.py writes the data and inlines this module).
// The wire is one InstancedMesh of unit cylinders, one per segment, placed between consecutive vertices
// at each frame; three.js and OrbitControls come from the page itself, gzipped (no network, no file://
// module loading).

const canvas = document.getElementById("replay-canvas");
const slider = document.getElementById("replay-slider");
const play = document.getElementById("replay-play");
const label = document.getElementById("replay-time");
const rate = document.getElementById("replay-rate");

function bytesOf(id) {
  return Uint8Array.from(atob(document.getElementById(id).textContent.trim()), (c) => c.charCodeAt(0));
}

async function gunzip(bytes) {
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("gzip"));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

function moduleUrl(text) {
  return URL.createObjectURL(new Blob([text], { type: "text/javascript" }));
}

async function loadThree() {
  const decoder = new TextDecoder();
  const threeUrl = moduleUrl(decoder.decode(await gunzip(bytesOf("three-gz"))));
  const orbitText = decoder.decode(await gunzip(bytesOf("orbit-controls-gz")))
    .replace(/from\s*['"]three['"]/g, `from "${threeUrl}"`);
  const THREE = await import(threeUrl);
  const { OrbitControls } = await import(moduleUrl(orbitText));
  return { THREE, OrbitControls };
}

async function loadPoints(data) {
  // Frame-differenced int16 codes; Int16Array arithmetic wraps as numpy's did, so the sum is exact.
  const codes = new Int16Array((await gunzip(bytesOf("replay-data-points"))).buffer);
  const stride = data.vertices * 3;
  for (let i = stride; i < codes.length; i++) codes[i] += codes[i - stride];
  const points = new Float32Array(codes.length);
  for (let i = 0; i < codes.length; i++) points[i] = data.origin_m[i % 3] + data.step_m * (codes[i] + 32768);
  return points;
}

function boundingBox(THREE, points) {
  const box = new THREE.Box3();
  const p = new THREE.Vector3();
  for (let i = 0; i < points.length; i += 3) box.expandByPoint(p.set(points[i], points[i + 1], points[i + 2]));
  return box;
}

async function main() {
  const data = JSON.parse(document.getElementById("replay-data").textContent);
  const { THREE, OrbitControls } = await loadThree();
  const points = await loadPoints(data);
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(canvas.clientWidth || canvas.width, canvas.clientHeight || canvas.height, false);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f4f4);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x777777, 2.0));
  const sun = new THREE.DirectionalLight(0xffffff, 1.5);
  sun.position.set(1, -1, 2);
  scene.add(sun);

  const box = boundingBox(THREE, points);
  const centre = box.getCenter(new THREE.Vector3());
  const size = box.getSize(new THREE.Vector3()).length();
  const camera = new THREE.PerspectiveCamera(35, canvas.width / canvas.height, size / 100, size * 20);
  camera.up.set(0, 0, 1);
  camera.position.set(centre.x, centre.y - 1.3 * size, centre.z + 0.5 * size);
  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(centre);
  controls.update();
  if (data.floor) {
    const grid = new THREE.GridHelper(3 * size, 30, 0x999999, 0xcccccc);
    grid.rotation.x = Math.PI / 2;  // GridHelper lies in x-z; the run's floor is z = 0
    grid.position.set(centre.x, centre.y, 0);
    scene.add(grid);
  }

  const segments = data.vertices - 1;
  const wire = new THREE.InstancedMesh(
    new THREE.CylinderGeometry(1, 1, 1, 10),
    new THREE.MeshStandardMaterial({ color: 0xffffff, metalness: 0.2, roughness: 0.5 }),
    segments);
  scene.add(wire);
  const before = new THREE.Color(0x3b6fb6);
  const after = new THREE.Color(0xe07020);
  const a = new THREE.Vector3(), b = new THREE.Vector3(), axis = new THREE.Vector3();
  const up = new THREE.Vector3(0, 1, 0), q = new THREE.Quaternion(), s = new THREE.Vector3();
  const m = new THREE.Matrix4();
  const radius = Math.max(data.wire_radius_m, size / 2000);

  function draw(frame) {
    const base = frame * data.vertices * 3;
    for (let k = 0; k < segments; k++) {
      a.fromArray(points, base + 3 * k);
      b.fromArray(points, base + 3 * k + 3);
      axis.subVectors(b, a);
      const length = axis.length();
      q.setFromUnitVectors(up, axis.normalize());
      // One radius longer than the chord, so that neighbours overlap at the joint instead of leaving a notch.
      m.compose(a.add(b).multiplyScalar(0.5), q, s.set(radius, length + radius, radius));
      wire.setMatrixAt(k, m);
      wire.setColorAt(k, data.released[frame] ? after : before);
    }
    wire.instanceMatrix.needsUpdate = true;
    wire.instanceColor.needsUpdate = true;
    const t = data.time_s[frame];
    label.value = `t = ${t >= 0 ? "+" : ""}${t.toFixed(3)} s ${data.released[frame] ? "after" : "before"} release`;
  }

  // Playback follows the clock: the simulated time shown is the time at the last anchor (play, a rate
  // change) plus the wall time since, times the rate, so a record of any frame rate plays at the chosen
  // speed (one frame per screen refresh would play a 240 fps record at a quarter of real time).
  let frame = 0, playing = false, anchor = null;
  function show(k) {
    frame = Math.max(0, Math.min(data.frames - 1, k));
    slider.value = String(frame);
    draw(frame);
  }
  function reanchor(now) {
    anchor = playing ? { wall: now, time: data.time_s[frame] } : null;
  }
  slider.addEventListener("input", () => { show(Number(slider.value)); reanchor(performance.now()); });
  rate.addEventListener("change", () => { reanchor(performance.now()); });
  play.addEventListener("click", () => {
    playing = !playing;
    play.textContent = playing ? "Pause" : "Play";
    if (playing && frame === data.frames - 1) show(0);
    reanchor(performance.now());
  });
  renderer.setAnimationLoop((now) => {
    if (playing && anchor !== null) {
      const target = anchor.time + Math.max(0, now - anchor.wall) / 1000 * Number(rate.value);
      let k = frame;
      while (k < data.frames - 1 && data.time_s[k + 1] <= target) k++;
      if (k !== frame) show(k);
      if (frame === data.frames - 1) { playing = false; play.textContent = "Play"; anchor = null; }
    }
    controls.update();
    renderer.render(scene, camera);
  });
  show(0);
  canvas.dataset.state = "ready";
}

main().catch((error) => {
  canvas.dataset.state = "failed";
  label.value = `The replay could not start: ${error.message}`;
  console.error(error);
});
