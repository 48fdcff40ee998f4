// The reference of `npm run bench:frames`: what any three.js page costs while it animates. One lit
// torus knot turning, six CSS2D labels, OrbitControls, `setAnimationLoop`, the same canvas size as the
// scenes. Nothing here is tuned: it is the plain way the three.js examples do it.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { CSS2DObject, CSS2DRenderer } from 'three/examples/jsm/renderers/CSS2DRenderer.js';

const host = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ antialias: true });
renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
renderer.setSize(host.clientWidth, host.clientHeight);
host.appendChild(renderer.domElement);
const labels = new CSS2DRenderer();
labels.setSize(host.clientWidth, host.clientHeight);
labels.domElement.style.position = 'absolute';
labels.domElement.style.inset = '0';
labels.domElement.style.pointerEvents = 'none';
host.appendChild(labels.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color(0xffffff);
const camera = new THREE.PerspectiveCamera(45, host.clientWidth / host.clientHeight, 0.05, 500);
camera.position.set(4.5, 3.2, 5.5);
camera.up.set(0, 0, 1);
scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 2.2);
sun.position.set(3, -2, 6);
scene.add(sun);
const controls = new OrbitControls(camera, renderer.domElement);

const knot = new THREE.Mesh(
  new THREE.TorusKnotGeometry(1, 0.3, 160, 24),
  new THREE.MeshStandardMaterial({ color: 0x0072b2, roughness: 0.5 }),
);
scene.add(knot);
const names = ['i', 'j', 'k', 'q', '−q', 'axis'];
names.forEach((name, n) => {
  const el = document.createElement('div');
  el.className = 'label';
  el.textContent = name;
  const label = new CSS2DObject(el);
  const a = (n / names.length) * Math.PI * 2;
  label.position.set(1.6 * Math.cos(a), 1.6 * Math.sin(a), 0.3);
  knot.add(label);
});

window.__frames = 0;
renderer.setAnimationLoop((t) => {
  knot.rotation.set(t / 1500, t / 2300, 0);
  controls.update();
  renderer.render(scene, camera);
  labels.render(scene, camera);
  window.__frames++;
});
