// The three.js classes the JetDDP viewer (viewer.js) uses: scripts/vendor_three bundles this
// entry (THREE_PACKAGE is replaced by the unpacked npm package) into three.min.js.
export {
  BoxGeometry, Box3, BufferGeometry, CapsuleGeometry, Color, ConeGeometry, CylinderGeometry,
  DirectionalLight, Euler, Float32BufferAttribute, GridHelper, Group, HemisphereLight, Line,
  LineBasicMaterial, Mesh, MeshBasicMaterial, MeshLambertMaterial, PerspectiveCamera,
  Quaternion, Scene, SphereGeometry, Vector3, WebGLRenderer
} from "THREE_PACKAGE/build/three.module.js";
export { OrbitControls } from "THREE_PACKAGE/examples/jsm/controls/OrbitControls.js";
