// Builds the three.js objects of a scene from the scene data (docs/viewer.md): static bodies,
// robots and objects (one group per link, posed from the exported link poses), roadmaps (one
// Points and one LineSegments object per roadmap) and robot paths. Nothing kinematic is
// computed here: every pose comes from the C++ side.
import * as THREE from 'three';

const materialCache = new Map();

function material([r, g, b, a]) {
  const key = `${r},${g},${b},${a}`;
  let m = materialCache.get(key);
  if (!m) {
    // Double-sided: triangle meshes from files do not always agree on their winding.
    m = new THREE.MeshLambertMaterial({ color: new THREE.Color(r, g, b), side: THREE.DoubleSide });
    if (a < 1) {
      m.transparent = true;
      m.opacity = a;
      m.depthWrite = false;
    }
    materialCache.set(key, m);
  }
  return m;
}

export function applyPose(object, p, offset = 0) {
  object.position.set(p[offset], p[offset + 1], p[offset + 2]);
  object.quaternion.set(p[offset + 3], p[offset + 4], p[offset + 5], p[offset + 6]);
}

function meshGeometry(mesh) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(mesh.positions, 3));
  g.setIndex(mesh.indices);
  const flat = g.toNonIndexed();  // faceted normals: triangle soups rarely share normals well
  flat.computeVertexNormals();
  g.dispose();
  return flat;
}

function shapeGeometry(shape, meshes, meshCache) {
  switch (shape.kind) {
    case 'box':
      return new THREE.BoxGeometry(shape.size[0], shape.size[1], shape.size[2]);
    case 'cylinder':  // asymov's cylinders have their axis along z, three's along y
      return new THREE.CylinderGeometry(shape.radius, shape.radius, shape.length, 32).rotateX(Math.PI / 2);
    case 'sphere':
      return new THREE.SphereGeometry(shape.radius, 32, 16);
    case 'mesh': {
      let g = meshCache.get(shape.mesh);
      if (!g) {
        g = meshGeometry(meshes[shape.mesh]);
        meshCache.set(shape.mesh, g);
      }
      return g;
    }
    default:
      throw new Error(`unknown shape kind '${shape.kind}'`);
  }
}

// A group holding the meshes of `shapes`; each mesh carries userData.label for hover names.
function shapeGroup(shapes, label, meshes, meshCache, pickables) {
  const group = new THREE.Group();
  for (const shape of shapes) {
    const mesh = new THREE.Mesh(shapeGeometry(shape, meshes, meshCache), material(shape.color));
    applyPose(mesh, shape.pose);
    mesh.userData.label = shape.name ? `${label}: ${shape.name}` : label;
    group.add(mesh);
    pickables.push(mesh);
  }
  return group;
}

// Returns {root, pickables, robots: [{name, object, group, links: [Group]}]}.
export function buildWorld(data) {
  const root = new THREE.Group();
  const pickables = [];
  const meshCache = new Map();
  for (const body of data.statics) {
    const g = shapeGroup(body.shapes, body.name, data.meshes, meshCache, pickables);
    g.name = body.name;
    applyPose(g, body.pose);
    root.add(g);
  }
  const robots = data.robots.map((robot) => {
    const group = new THREE.Group();
    group.name = robot.name;
    const kind = robot.object ? 'object' : 'robot';
    const links = robot.links.map((link, i) => {
      const label = robot.object ? `${robot.name} (${kind})` : `${robot.name}/${link.name} (${kind})`;
      const g = shapeGroup(link.shapes, label, data.meshes, meshCache, pickables);
      g.name = `${robot.name}/${link.name}`;
      applyPose(g, robot.initial, i * 7);
      group.add(g);
      return g;
    });
    root.add(group);
    return { name: robot.name, object: robot.object, group, links };
  });
  return { root, pickables, robots };
}

// One roadmap: its nodes as one Points object and its edges as one LineSegments object.
export function buildRoadmap(roadmap, color, nodeSize) {
  const group = new THREE.Group();
  group.name = `roadmap ${roadmap.name}`;
  const positions = new THREE.Float32BufferAttribute(roadmap.nodes, 3);
  const nodesGeometry = new THREE.BufferGeometry();
  nodesGeometry.setAttribute('position', positions);
  const points = new THREE.Points(
    nodesGeometry, new THREE.PointsMaterial({ color, size: nodeSize, sizeAttenuation: true }));
  group.add(points);
  if (roadmap.edges.length > 0) {
    const edgesGeometry = new THREE.BufferGeometry();
    edgesGeometry.setAttribute('position', positions);
    edgesGeometry.setIndex(roadmap.edges);
    const lines = new THREE.LineSegments(
      edgesGeometry, new THREE.LineBasicMaterial({ color, transparent: true, opacity: 0.45 }));
    group.add(lines);
  }
  group.visible = false;
  return group;
}

// The path of a robot: the origin of its first link at every keyframe of its track, as one line.
export function buildPath(track, color) {
  const points = [];
  for (const p of track.poses) points.push(p[0], p[1], p[2] + 0.02);
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
  const line = new THREE.Line(g, new THREE.LineBasicMaterial({ color }));
  line.name = 'path';
  return line;
}

// A distinct colour for the k-th of n items (roadmaps, paths).
export function paletteColor(k, n) {
  return new THREE.Color().setHSL((k / Math.max(1, n)) % 1, 0.8, 0.45);
}
