// The report's 3D view: one scene.glb in a canvas, seen first from the
// capture's camera (the glTF camera at the origin), then orbited with the
// mouse. Bundled with three.js into ../viewer.js (see ../MANIFEST.md);
// exposes window.GcaspViewer.show(container, glbBase64) -> Promise.
import * as THREE from 'three';
import {GLTFLoader} from 'three/examples/jsm/loaders/GLTFLoader.js';
import {OrbitControls} from 'three/examples/jsm/controls/OrbitControls.js';

function decodeBase64(text) {
  const bytes = atob(text);
  const buffer = new Uint8Array(bytes.length);
  for (let i = 0; i < bytes.length; ++i) buffer[i] = bytes.charCodeAt(i);
  return buffer.buffer;
}

let active = null;  // one WebGL context at a time: the last view shown

function show(container, glbBase64) {
  if (active) active.dispose();
  const width = container.clientWidth || 640, height = container.clientHeight || 480;
  const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setSize(width, height);
  renderer.setClearColor(0x20242a);
  container.replaceChildren(renderer.domElement);
  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 2.0));
  const light = new THREE.DirectionalLight(0xffffff, 1.5);
  light.position.set(-0.3, 0.6, 1.0);
  scene.add(light);
  const camera = new THREE.PerspectiveCamera(50, width / height, 0.01, 50);
  const controls = new OrbitControls(camera, renderer.domElement);
  let frame = 0;
  const draw = () => {
    controls.update();
    renderer.render(scene, camera);
    frame = requestAnimationFrame(draw);
  };
  active = {
    dispose() {
      cancelAnimationFrame(frame);
      controls.dispose();
      renderer.dispose();
      renderer.forceContextLoss();
    }
  };
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(decodeBase64(glbBase64), '', (gltf) => {
      scene.add(gltf.scene);
      gltf.scene.updateMatrixWorld(true);
      const box = new THREE.Box3().setFromObject(gltf.scene);
      const center = box.isEmpty() ? new THREE.Vector3(0, 0, -1) : box.getCenter(new THREE.Vector3());
      const glCamera = gltf.cameras.length ? gltf.cameras[0] : null;
      if (glCamera) {
        camera.fov = glCamera.fov;
        camera.position.setFromMatrixPosition(glCamera.matrixWorld);
      }
      camera.aspect = width / height;
      camera.updateProjectionMatrix();
      controls.target.copy(center);
      draw();
      resolve(gltf.scene.children.length);
    }, reject);
  });
}

window.GcaspViewer = {show, threeRevision: THREE.REVISION};
