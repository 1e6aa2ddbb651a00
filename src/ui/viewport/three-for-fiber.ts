// What react-three-fiber sees as `three` in the build (vite.config.ts, fiberThree): its Canvas
// extends its JSX catalogue with `import * as THREE from 'three'`, which would keep every class of
// three in the page's first load. These are the classes Sway's JSX names (<mesh>, <points>,
// <lineSegments>, <color>) and those fiber's own code reads. A new lowercase JSX element needs its
// class here, or fiber says it is "not part of the THREE namespace" (tests/unit/three-for-fiber.test.ts
// finds the elements in ui/viewport and fails first).
export {
  // Sway's JSX elements.
  Color,
  LineSegments,
  Mesh,
  Points,
  // What fiber itself reads from the namespace.
  ACESFilmicToneMapping,
  BasicShadowMap,
  Clock,
  ColorManagement,
  Layers,
  LinearSRGBColorSpace,
  NoToneMapping,
  Object3D,
  OrthographicCamera,
  PCFShadowMap,
  PCFSoftShadowMap,
  PerspectiveCamera,
  RGBAFormat,
  Raycaster,
  SRGBColorSpace,
  Scene,
  ShaderMaterial,
  UnsignedByteType,
  VSMShadowMap,
  Vector2,
  Vector3,
  WebGLRenderer,
} from 'three';
