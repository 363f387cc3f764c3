// The 3D scene: the model's surface mesh (positions updated in place, the
// topology once), the cloud, and foxglove.SceneUpdate entities (spheres,
// arrows, line lists, triangle lists) — all in C, under a root whose
// transform is X_BC when the page shows frame B.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { bytesOf } from "/connection.js";

function color3(c) { return new THREE.Color(c.r, c.g, c.b); }
function material(c) {
  return new THREE.MeshLambertMaterial({ color: color3(c), transparent: c.a < 1, opacity: c.a,
                                         depthWrite: c.a >= 1, side: THREE.DoubleSide });
}

// Decodes a foxglove.PointCloud of float32 fields into {count, fields: {name: Float32Array}}.
export function decodeCloud(msg) {
  const bytes = bytesOf(msg.data);
  const view = new DataView(bytes.buffer);
  const count = Math.floor(bytes.length / msg.point_stride);
  const fields = {};
  for (const f of msg.fields) {
    const a = new Float32Array(count);
    for (let i = 0; i < count; ++i) a[i] = view.getFloat32(i * msg.point_stride + f.offset, true);
    fields[f.name] = a;
  }
  return { count, fields };
}

export class Scene {
  constructor(container) {
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setClearColor(0x1d1f24);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.6));
    const light = new THREE.DirectionalLight(0xffffff, 1.4);
    light.position.set(0.3, -1, -1);
    this.scene.add(light);
    this.root = new THREE.Group();  // frame C
    this.scene.add(this.root);
    this.camera = new THREE.PerspectiveCamera(50, 1, 0.005, 20);
    this.camera.up.set(0, -1, 0);  // C: y down, looking along +z, as the camera sees
    this.camera.position.set(0.15, -0.15, -0.05);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0, 0, 0.5);
    this.frame = "C";
    this.X_BC = null;
    this.colourBy = "displacement";
    this.entities = new Map();  // entity id -> THREE.Group
    this.mesh = null;
    this.meshVertices = 0;
    this.meshTriangles = 0;
    this.framed = false;
    const cloudGeometry = new THREE.BufferGeometry();
    this.cloud = new THREE.Points(cloudGeometry, new THREE.PointsMaterial({ color: 0xeeeeee, size: 2, sizeAttenuation: false }));
    this.cloudPoints = 0;
    this.root.add(this.cloud);
    this.resize(container);
    new ResizeObserver(() => this.resize(container)).observe(container);
  }

  resize(container) {
    const w = container.clientWidth || 800, h = container.clientHeight || 600;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  setTopology(msg) {
    const tri = new Uint32Array(bytesOf(msg.triangles).buffer);
    if (this.mesh) { this.root.remove(this.mesh); this.mesh.geometry.dispose(); }
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(new Float32Array(3 * msg.n_nodes), 3));
    g.setAttribute("color", new THREE.BufferAttribute(new Float32Array(3 * msg.n_nodes), 3));
    g.setIndex(new THREE.BufferAttribute(tri, 1));
    this.mesh = new THREE.Mesh(g, new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide }));
    this.meshVertices = msg.n_nodes;
    this.meshTriangles = msg.n_triangles;
    this.root.add(this.mesh);
  }

  setNodes(msg) {
    if (!this.mesh) return false;
    const { count, fields } = decodeCloud(msg);
    if (count !== this.meshVertices) return false;  // a topology of another size: wait for the new one
    const pos = this.mesh.geometry.attributes.position, col = this.mesh.geometry.attributes.color;
    const scalar = fields[this.colourBy];
    let max = 1e-3;  // colour scale: 0 .. max(1 mm, largest value)
    for (let i = 0; i < count; ++i) max = Math.max(max, scalar[i]);
    const c = new THREE.Color();
    for (let i = 0; i < count; ++i) {
      pos.array[3 * i] = fields.x[i]; pos.array[3 * i + 1] = fields.y[i]; pos.array[3 * i + 2] = fields.z[i];
      c.setHSL(0.66 * (1 - scalar[i] / max), 0.8, 0.5);  // blue (0) .. red (max)
      col.array[3 * i] = c.r; col.array[3 * i + 1] = c.g; col.array[3 * i + 2] = c.b;
    }
    pos.needsUpdate = true; col.needsUpdate = true;
    this.mesh.geometry.computeVertexNormals();
    this.mesh.geometry.computeBoundingSphere();
    if (!this.framed) this.frameOn(this.mesh.geometry.boundingSphere);
    this.colourMax = max;
    return true;
  }

  frameOn(sphere) {
    this.framed = true;
    const c = sphere.center, r = Math.max(sphere.radius, 0.02);
    this.controls.target.copy(c);
    this.camera.position.set(c.x + 2.5 * r, c.y - 2.5 * r, c.z - 4 * r);
    this.controls.update();
  }

  setCloud(msg) {
    const { count, fields } = decodeCloud(msg);
    const xyz = new Float32Array(3 * count);
    for (let i = 0; i < count; ++i) { xyz[3 * i] = fields.x[i]; xyz[3 * i + 1] = fields.y[i]; xyz[3 * i + 2] = fields.z[i]; }
    this.cloud.geometry.setAttribute("position", new THREE.BufferAttribute(xyz, 3));
    this.cloud.geometry.computeBoundingSphere();
    this.cloudPoints = count;
  }

  // foxglove.SceneUpdate: each entity replaces the previous one of its id.
  applySceneUpdate(msg) {
    for (const e of msg.entities) {
      const old = this.entities.get(e.id);
      if (old) { this.root.remove(old); old.traverse((o) => { if (o.geometry) o.geometry.dispose(); }); }
      const g = new THREE.Group();
      g.userData.counts = { spheres: e.spheres.length, arrows: e.arrows.length, lines: e.lines.length,
                            triangles: e.triangles.length };
      for (const s of e.spheres) {
        const m = new THREE.Mesh(new THREE.SphereGeometry(s.size.x / 2, 16, 12), material(s.color));
        m.position.set(s.pose.position.x, s.pose.position.y, s.pose.position.z);
        g.add(m);
      }
      for (const a of e.arrows) g.add(this.arrow(a));
      for (const l of e.lines) {
        const pts = l.points.map((p) => new THREE.Vector3(p.x, p.y, p.z));
        g.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(pts),
                                     new THREE.LineBasicMaterial({ color: color3(l.color) })));
      }
      for (const t of e.triangles) {
        const geo = new THREE.BufferGeometry();
        geo.setAttribute("position", new THREE.BufferAttribute(new Float32Array(t.points.flatMap((p) => [p.x, p.y, p.z])), 3));
        if (t.indices.length) geo.setIndex(t.indices);
        geo.computeVertexNormals();
        g.add(new THREE.Mesh(geo, material(t.color)));
      }
      g.name = e.id;
      this.entities.set(e.id, g);
      this.root.add(g);
    }
  }

  arrow(a) {
    const q = new THREE.Quaternion(a.pose.orientation.x, a.pose.orientation.y, a.pose.orientation.z, a.pose.orientation.w);
    const dir = new THREE.Vector3(1, 0, 0).applyQuaternion(q);
    const origin = new THREE.Vector3(a.pose.position.x, a.pose.position.y, a.pose.position.z);
    const length = a.shaft_length + a.head_length;
    return new THREE.ArrowHelper(dir, origin, Math.max(length, 1e-6), color3(a.color), a.head_length, a.head_diameter);
  }

  setFrameTransform(msg) {
    if (msg.parent_frame_id !== "B" || msg.child_frame_id !== "C") return;
    const t = msg.translation, r = msg.rotation;
    this.X_BC = new THREE.Matrix4().compose(new THREE.Vector3(t.x, t.y, t.z), new THREE.Quaternion(r.x, r.y, r.z, r.w),
                                            new THREE.Vector3(1, 1, 1));
    this.applyFrame();
  }

  setFrame(frame) {
    this.frame = frame;
    this.camera.up.set(0, frame === "B" ? 0 : -1, frame === "B" ? 1 : 0);
    this.framed = false;
    this.applyFrame();
  }

  applyFrame() {
    this.root.matrixAutoUpdate = false;
    this.root.matrix.copy(this.frame === "B" && this.X_BC ? this.X_BC : new THREE.Matrix4());
    this.root.matrixWorldNeedsUpdate = true;
    if (!this.framed && this.mesh) {
      this.root.updateMatrixWorld(true);
      const s = this.mesh.geometry.boundingSphere.clone().applyMatrix4(this.root.matrix);
      this.frameOn(s);
    }
  }

  counts(id) { const g = this.entities.get(id); return g ? g.userData.counts : null; }

  render() { this.controls.update(); this.renderer.render(this.scene, this.camera); }
}
