// The three.js side of Scene3D: owns the renderer, camera, controls and the meshes for one
// ViewModel. It renders on demand only (model, size or camera changed) and reports where its
// labels and handles landed on screen so the component can place HTML text over the canvas.

import {
  Color,
  ConeGeometry,
  CylinderGeometry,
  DirectionalLight,
  DoubleSide,
  Float32BufferAttribute,
  BufferGeometry,
  Group,
  BackSide,
  FrontSide,
  HemisphereLight,
  InstancedMesh,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  PerspectiveCamera,
  PlaneGeometry,
  Quaternion,
  Raycaster,
  Scene,
  SphereGeometry,
  Vector2,
  Vector3,
  WebGLRenderer,
  Object3D,
  type Material,
} from 'three';
import type { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import type { V3, ViewModel } from '../types';
import {
  PAGE_BACKGROUND,
  STATE_COLOURS,
  TERM_COLOURS,
  caseColour,
  caseStyle,
  hexToInt,
} from '../palette';
import {
  add,
  anyPerpendicular,
  clipPlanes,
  closestTOnLine,
  distance,
  dot as dotV,
  framingDistance,
  fromView,
  handlesFor,
  isFiniteV,
  len,
  normalLength,
  normalize,
  rayExtent,
  scale,
  sceneBounds,
  sub,
  toViewBounds,
  toViewModel,
  v3,
  viewRay,
  type Bounds,
  type Handle,
  type HandleId,
  type ViewFrame,
} from '../geom';
import { formatDistinct, formatTicks, niceStep, niceTicks } from '../format';
import { softwareWebGL } from './software';

/** A text label anchored at a point in view units; `cls` picks its CSS look. */
export interface LabelSpec {
  readonly text: string;
  readonly anchor: V3;
  readonly colour: string;
  readonly cls: 'marker' | 'handle' | 'tick' | 'note';
  /** For a handle's label: which handle (exposed as data-handle for tests and tools). */
  readonly handle?: HandleId;
}

/** A label or handle projected to canvas pixels; visible is false behind the camera. */
export interface ScreenPoint {
  readonly x: number;
  readonly y: number;
  readonly visible: boolean;
}

export interface RenderReport {
  readonly labels: readonly LabelSpec[];
  readonly labelPoints: readonly ScreenPoint[];
}

const FOV = 40;
const UP = new Vector3(0, 1, 0);
/**
 * Which faces a material draws: both (a transparent one in two passes, see translucent()), one
 * side, or both in a single pass even when transparent (for flat shapes).
 */
type Faces = 'both' | 'front' | 'back' | 'one-pass';
/** niceTicks(lo, hi, 8) gives at most 10 ticks; more are not drawn. */
const MAX_TICKS = 12;
/** Seven handle kinds exist (O, D, P₀, n, C, r, the probe). */
const MAX_HANDLES = 8;
/** A tick bar's thickness (px at the orbit target), as the tubes'. */
const TICK_PX = 1.6;
/**
 * On a CPU renderer, the resolution of the frames drawn while input streams in (a drag, a held
 * key): 0.6 of it is a third of the pixels, and the draw competes for the same cores as the
 * page's own work, so each input's frame is shown sooner (radius-field arrow keys back to back,
 * 250 presses a side, paired A/B on SwiftShader: Event Timing mean 61 → 49 ms, p98 104 → 80 ms;
 * a 3D handle's keys 46 → 43 ms). SETTLE_MS after the last change the view is drawn sharp again.
 */
const INTERACTIVE_SCALE = 0.6;
const SETTLE_MS = 150;

export class SceneRenderer {
  readonly renderer: WebGLRenderer;
  readonly camera = new PerspectiveCamera(FOV, 1, 0.01, 1000);
  /**
   * Orbit and zoom, fetched after the first frame (the first image does not need them, and they
   * are ~5 KB of the page's first-screen JavaScript); null until then. They share `target`.
   */
  private controls: OrbitControls | null = null;
  private controlsRequested = false;
  private orbitEnabled = true;
  private disposed = false;
  /** The point the camera orbits and looks at (the controls' target, once they exist). */
  private readonly target = new Vector3();
  private distanceLimits = { min: 0, max: Infinity };
  private readonly scene = new Scene();
  private readonly content = new Group();
  private readonly handleGroup = new Group();
  private readonly geo: ReturnType<typeof sceneGeometry>;
  /** Meshes reused by every rebuild, taken in build order (a change allocates no objects). */
  private readonly pool = new MeshPool();
  /** The primitives' own objects, kept across rebuilds (only their transforms change). */
  private readonly planeSurf: Mesh;
  private readonly planeGrid: LineSegments;
  private readonly sphereGroup = new Group();
  /** The translucent sphere's inside, then its outside (see translucent()). */
  private readonly sphereBack: Mesh;
  private readonly sphereFront: Mesh;
  private readonly sphereWire: LineSegments;
  /**
   * The t axis's tick bars as one instanced mesh: one draw call instead of one per tick (each
   * call costs ~0.1–0.2 ms in software WebGL and ~20 µs of three.js on any machine).
   */
  private readonly tickBars: InstancedMesh;
  /** Each tick bar's ends (view units); its thickness is set per render, like the tubes'. */
  private tickEnds: Array<{ p: V3; q: V3 }> = [];
  /** Handle halos and cores: two instanced meshes (two draw calls) for every handle. */
  private readonly halos: InstancedMesh;
  private readonly cores: InstancedMesh;
  /** Composes instance matrices (never shared beyond one call). */
  private readonly scratch = new Object3D();
  private readonly colours = new Map<string, Color>();
  private readonly mats = new Map<string, Material>();
  /** Dashed tubes' shapes by dash count. */
  private readonly dashes = new Map<number, BufferGeometry>();
  /** The model as given (world units) and its bounds, which size the keyboard and drag steps. */
  private model: ViewModel | null = null;
  private bounds: Bounds = { center: v3(0, 0, 0), radius: 1 };
  /** World bounds the camera was last framed on: the world-to-view map (see ViewFrame). */
  private frameW: ViewFrame | null = null;
  /** The model in view units, and its bounds: everything three.js sees is near 1 in size. */
  private view: ViewModel | null = null;
  private viewBounds: Bounds = { center: v3(0, 0, 0), radius: 1 };
  /** View-unit bounds the camera was placed on, kept for a resize. */
  private framed: Bounds | null = null;
  /** The reader orbited or zoomed since the last framing: a resize then keeps their camera. */
  private userMoved = false;
  private width = 1;
  private height = 1;
  private pending = 0;
  private lost = false;
  /** Drawing WebGL on the CPU (software.ts): frames during input are drawn at lower resolution. */
  private readonly software: boolean;
  private dpr = 1;
  /** The drawing buffer's resolution as a fraction of full, now and for the next frame. */
  private scale = 1;
  private nextScale = 1;
  private settleTimer: ReturnType<typeof setTimeout> | undefined;
  private drawn = false;
  /** Meshes whose size is a fixed number of pixels, rescaled on every render. */
  private screenSized: Array<{ obj: Object3D; px: number }> = [];
  /** Tubes whose thickness is a fixed number of pixels at the orbit target. */
  private tubes: Array<{ obj: Object3D; px: number }> = [];
  private labels: LabelSpec[] = [];
  private handleLabels: LabelSpec[] = [];
  /** The handles, their points in view units (see project, pointerRay, toWorld). */
  handles: Handle[] = [];
  hovered: HandleId | null = null;
  selected: HandleId | null = null;
  private readonly raycaster = new Raycaster();

  constructor(
    readonly canvas: HTMLCanvasElement,
    private readonly onRender: (r: RenderReport) => void,
  ) {
    // Ask for the context ourselves: without WebGL 2 this throws a clear error for the view's
    // notice, instead of three.js logging a console error first.
    // Multisampling is what the CPU renderer spends most on (SwiftShader: 29 → 12 ms a frame
    // for the sphere view, and the page's commit waits for it on every input): software WebGL
    // gets aliased edges, every GPU keeps 4× MSAA.
    const software = softwareWebGL(canvas.ownerDocument);
    this.software = software;
    const antialias = !software;
    this.geo = sceneGeometry(software);
    const context = canvas.getContext('webgl2', {
      antialias,
      alpha: false,
      depth: true,
      stencil: false,
      premultipliedAlpha: true,
      preserveDrawingBuffer: false,
    });
    if (!context) throw new Error('WebGL 2 is not available');
    this.renderer = new WebGLRenderer({ canvas, context, antialias, alpha: false });
    this.renderer.setClearColor(new Color(PAGE_BACKGROUND), 1);
    this.scene.add(new HemisphereLight(0xffffff, 0x8a8a8a, 2.4));
    const sun = new DirectionalLight(0xffffff, 1.6);
    sun.position.set(3, 5, 4);
    this.scene.add(sun, this.content, this.handleGroup);

    // A flat square never covers itself: one double-sided pass draws what two passes would.
    this.planeSurf = new Mesh(
      this.geo.square,
      this.mat('basic', TERM_COLOURS.P0, 0.1, false, 'one-pass'),
    );
    this.planeGrid = new LineSegments(this.geo.grid, this.mat('line', TERM_COLOURS.P0, 0.45));
    this.sphereBack = new Mesh(
      this.geo.sphere,
      this.mat('lambert', TERM_COLOURS.C, 0.22, false, 'back'),
    );
    this.sphereFront = new Mesh(
      this.geo.sphere,
      this.mat('lambert', TERM_COLOURS.C, 0.22, false, 'front'),
    );
    this.sphereWire = new LineSegments(this.geo.wire, this.mat('line', TERM_COLOURS.C, 0.5));
    for (const m of [
      this.planeSurf,
      this.planeGrid,
      this.sphereBack,
      this.sphereFront,
      this.sphereWire,
    ])
      m.renderOrder = 1;
    this.sphereGroup.matrixAutoUpdate = false;
    this.sphereGroup.add(this.sphereBack, this.sphereFront, this.sphereWire);

    this.tickBars = new InstancedMesh(
      this.geo.cyl,
      this.mat('basic', STATE_COLOURS.ray, 1, true),
      MAX_TICKS,
    );
    // Instances move every render: no bounding sphere to keep current (the bars are tiny).
    this.tickBars.frustumCulled = false;
    // White materials: each instance's colour is its own (instanceColor multiplies it).
    this.halos = new InstancedMesh(
      this.geo.ball,
      this.mat('overlay', '#ffffff', 1, true),
      MAX_HANDLES,
    );
    this.cores = new InstancedMesh(
      this.geo.ball,
      this.mat('overlay', '#ffffff', 1, true),
      MAX_HANDLES,
    );
    const white = new Color(0xffffff);
    for (const m of [this.halos, this.cores]) {
      m.frustumCulled = false;
      m.count = 0;
      // Set before the first render, so the shader is compiled with per-instance colours.
      for (let i = 0; i < MAX_HANDLES; i++) m.setColorAt(i, white);
      this.handleGroup.add(m);
    }
    this.halos.renderOrder = 9;
    this.cores.renderOrder = 10;
  }

  /** Orbiting on or off (off while a handle is dragged); kept until the controls arrive. */
  setOrbit(enabled: boolean): void {
    this.orbitEnabled = enabled;
    if (this.controls) this.controls.enabled = enabled;
  }

  /** Fetches the orbit controls once, when the browser is idle after the first frame. */
  private loadControls(): void {
    if (this.controlsRequested) return;
    this.controlsRequested = true;
    const start = (): void => {
      void import('three/examples/jsm/controls/OrbitControls.js').then(({ OrbitControls }) => {
        if (this.disposed) return;
        const c = new OrbitControls(this.camera, this.canvas);
        c.target = this.target;
        c.enableDamping = false;
        c.minDistance = this.distanceLimits.min;
        c.maxDistance = this.distanceLimits.max;
        c.enabled = this.orbitEnabled;
        c.addEventListener('change', () => this.requestRender());
        c.addEventListener('start', () => (this.userMoved = true));
        c.update();
        this.controls = c;
      });
    };
    if (typeof requestIdleCallback === 'function') requestIdleCallback(start, { timeout: 500 });
    else setTimeout(start, 50);
  }

  get contextLost(): boolean {
    return this.lost;
  }

  /** Marks the GL context lost (no rendering) or restored (rebuild everything, then render). */
  setContextLost(lost: boolean): void {
    this.lost = lost;
    if (lost) {
      cancelAnimationFrame(this.pending);
      this.pending = 0;
    } else {
      // three.js rebuilt its GL state on restore, clear colour included: set ours again.
      this.renderer.setClearColor(new Color(PAGE_BACKGROUND), 1);
      if (this.model) this.setModel(this.model, { keepCamera: true });
    }
  }

  setSize(width: number, height: number, dpr: number): void {
    this.width = Math.max(1, Math.round(width));
    this.height = Math.max(1, Math.round(height));
    this.dpr = Math.min(2, Math.max(1, dpr));
    this.applySize();
    this.camera.aspect = this.width / this.height;
    if (this.framed && !this.userMoved) this.frame(this.framed);
    this.requestRender(false);
  }

  /** Rebuilds the meshes for a new model; reframes the camera when the scene's size changed a lot. */
  setModel(model: ViewModel, opts: { keepCamera?: boolean } = {}): void {
    this.model = model;
    this.bounds = sceneBounds(model);
    const f = this.frameW;
    const far =
      !f ||
      this.bounds.radius > f.radius * 2.5 ||
      this.bounds.radius < f.radius / 4 ||
      distance(this.bounds.center, f.center) > f.radius * 1.5;
    if (!f || (far && !opts.keepCamera)) this.reframe();
    else this.toView();
    this.build();
    this.requestRender();
  }

  /** Puts the camera back on the whole scene. */
  resetView(): void {
    if (!this.model) return;
    this.reframe();
    this.build();
    this.requestRender();
  }

  /** A view-unit point (a handle, a pointer hit) in world units, for the value a drag proposes. */
  toWorld(p: V3): V3 {
    return fromView(p, this.frameW ?? this.bounds);
  }

  /** The t on the model's ray closest to the pointer at canvas pixel (x, y), or null. */
  probeT(x: number, y: number): number | null {
    if (!this.model || !this.view) return null;
    const { u, perT } = viewRay(this.model.direction, this.frameW ?? this.bounds);
    if (!u) return null;
    const { eye, dir } = this.pointerRay(x, y);
    // Along the unit direction (a view length), then into t: D / radius itself may underflow.
    const s = closestTOnLine(this.view.origin, u, eye, dir);
    if (s === null) return null;
    const t = s / perT;
    return Number.isFinite(t) ? t : null;
  }

  /** The world-to-view map becomes the current bounds; the camera looks at all of them. */
  private reframe(): void {
    this.frameW = this.bounds;
    this.toView();
    this.frame(this.viewBounds);
  }

  private toView(): void {
    if (!this.model) return;
    const f = this.frameW ?? this.bounds;
    this.view = toViewModel(this.model, f);
    this.viewBounds = toViewBounds(this.bounds, f);
  }

  /**
   * Draws in the next frame. `interactive`: the frame shows a change the reader is making (a
   * scene edit, a drag, an orbit, a hover), drawn at lower resolution on a CPU renderer until
   * changes pause; a resize or a restored context draws at full resolution at once.
   */
  requestRender(interactive = true): void {
    if (this.software && interactive && this.drawn) {
      this.nextScale = INTERACTIVE_SCALE;
      clearTimeout(this.settleTimer);
      this.settleTimer = setTimeout(() => {
        this.settleTimer = undefined;
        if (this.scale !== 1 || this.nextScale !== 1) this.requestRender(false);
      }, SETTLE_MS);
    } else if (!interactive) this.nextScale = 1;
    if (this.pending || this.lost) return;
    this.pending = requestAnimationFrame(() => {
      this.pending = 0;
      this.render();
    });
  }

  /** Renders now (used by requestRender's frame, and by tests wanting a synchronous frame). */
  render(): void {
    if (this.lost || !this.view) return;
    if (this.scale !== this.nextScale) {
      this.scale = this.nextScale;
      this.applySize();
    }
    this.drawn = true;
    const target = this.target;
    const d = this.camera.position.distanceTo(target);
    const { near, far } = clipPlanes(d, this.viewBounds.radius);
    this.camera.near = near;
    this.camera.far = far;
    this.camera.updateProjectionMatrix();
    this.camera.updateMatrixWorld();
    this.layoutHandles();
    const wpp = (dist: number): number =>
      (2 * dist * Math.tan(((FOV / 2) * Math.PI) / 180)) / this.height;
    const camPos = this.camera.position;
    for (const { obj, px } of this.screenSized) {
      const s = px * wpp(obj.position.distanceTo(camPos));
      if (Number.isFinite(s) && s > 0) obj.scale.setScalar(s);
    }
    const tubeScale = wpp(d);
    for (const { obj, px } of this.tubes) {
      const r = px * tubeScale;
      obj.scale.x = r;
      obj.scale.z = r;
    }
    this.placeTickBars(TICK_PX * tubeScale);
    this.renderer.render(this.scene, this.camera);
    this.submit();
    // Handle labels first (they never move), then markers, notes and ticks: the later ones
    // step around the earlier ones.
    const rank = { handle: 0, marker: 1, note: 2, tick: 3 } as const;
    const labels = [...this.handleLabels, ...this.labels].sort((p, q) => rank[p.cls] - rank[q.cls]);
    this.onRender({ labels, labelPoints: labels.map((l) => this.project(l.anchor)) });
    this.loadControls();
  }

  /** Sizes the drawing buffer: the CSS size × the device pixel ratio × the current scale. */
  private applySize(): void {
    this.renderer.setPixelRatio(this.dpr * this.scale);
    this.renderer.setSize(this.width, this.height, false);
  }

  /**
   * Starts drawing the frame now. Left alone, its commands wait until the compositor's commit
   * asks for the canvas, and on a CPU renderer (which must copy the canvas into a software
   * compositor) that commit then waits for the whole draw, 10–15 ms at every input. A fence
   * with the flush bit makes the GPU process submit the work at once (a plain flush only moves
   * the commands across), so the draw runs beside this frame's style, layout and paint.
   */
  private submit(): void {
    const gl = this.renderer.getContext();
    if (!(gl instanceof WebGL2RenderingContext)) return;
    const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    if (sync) {
      gl.clientWaitSync(sync, gl.SYNC_FLUSH_COMMANDS_BIT, 0);
      gl.deleteSync(sync);
    }
    gl.flush();
  }

  /** Canvas-pixel position of a point in view units. */
  project(p: V3): ScreenPoint {
    const v = new Vector3(p.x, p.y, p.z).project(this.camera);
    const visible = v.z > -1 && v.z < 1 && Number.isFinite(v.x) && Number.isFinite(v.y);
    return {
      x: ((v.x + 1) / 2) * this.width,
      y: ((1 - v.y) / 2) * this.height,
      visible,
    };
  }

  /** The pointer's ray through canvas pixel (x, y), in view units. */
  pointerRay(x: number, y: number): { eye: V3; dir: V3 } {
    this.raycaster.setFromCamera(
      new Vector2((x / this.width) * 2 - 1, 1 - (y / this.height) * 2),
      this.camera,
    );
    const { origin, direction } = this.raycaster.ray;
    return {
      eye: v3(origin.x, origin.y, origin.z),
      dir: v3(direction.x, direction.y, direction.z),
    };
  }

  /** The camera's forward and screen-right unit vectors. */
  cameraAxes(): { forward: V3; right: V3 } {
    const f = new Vector3();
    this.camera.getWorldDirection(f);
    const r = new Vector3().crossVectors(f, this.camera.up).normalize();
    return { forward: v3(f.x, f.y, f.z), right: v3(r.x, r.y, r.z) };
  }

  /** The scene's bounds in world units (they size the keyboard and drag steps). */
  get sceneBounds(): Bounds {
    return this.bounds;
  }

  dispose(): void {
    cancelAnimationFrame(this.pending);
    clearTimeout(this.settleTimer);
    this.disposed = true;
    this.controls?.dispose();
    this.content.clear();
    this.handleGroup.clear();
    this.tickBars.dispose();
    this.halos.dispose();
    this.cores.dispose();
    for (const g of Object.values(this.geo)) g.dispose();
    for (const g of this.dashes.values()) g.dispose();
    for (const m of this.mats.values()) m.dispose();
    this.renderer.dispose();
  }

  /** Places the camera on bounds given in view units. */
  private frame(b: Bounds): void {
    this.framed = b;
    this.userMoved = false;
    const dist = framingDistance(b, FOV, this.camera.aspect);
    const dir = new Vector3(0.85, 0.55, 1.45).normalize();
    const c = new Vector3(b.center.x, b.center.y, b.center.z);
    this.camera.position.copy(c).addScaledVector(dir, dist);
    this.camera.up.copy(UP);
    this.target.copy(c);
    this.distanceLimits = { min: dist * 0.05, max: dist * 8 };
    this.camera.lookAt(c);
    if (this.controls) {
      this.controls.minDistance = this.distanceLimits.min;
      this.controls.maxDistance = this.distanceLimits.max;
      this.controls.update();
    }
  }

  /**
   * The shared material of a kind, colour and opacity. Instanced meshes get their own: three.js
   * compiles a material for instancing or not, and one material drawn both ways switches (and
   * looks up) its shader program on every switch, every frame.
   */
  private mat(
    kind: 'basic' | 'lambert' | 'line' | 'overlay',
    colour: string,
    opacity = 1,
    instanced = false,
    faces: Faces = 'both',
  ): Material {
    const key = `${kind}:${colour}:${opacity}${instanced ? ':instanced' : ''}:${faces}`;
    let m = this.mats.get(key);
    if (!m) {
      // Overlays go in three.js's transparent pass (drawn last, in renderOrder) so that
      // handles and markers stay on top of the translucent window band and surfaces.
      const transparent = opacity < 1 || kind === 'overlay';
      const common = {
        color: hexToInt(colour),
        transparent,
        opacity,
        depthWrite: !transparent,
      };
      const side = faces === 'back' ? BackSide : faces === 'front' ? FrontSide : DoubleSide;
      const forceSinglePass = faces === 'one-pass';
      m =
        kind === 'lambert'
          ? new MeshLambertMaterial({ ...common, side, forceSinglePass })
          : kind === 'line'
            ? new LineBasicMaterial(common)
            : kind === 'overlay'
              ? new MeshBasicMaterial({ ...common, depthTest: false, depthWrite: false })
              : new MeshBasicMaterial({ ...common, side, forceSinglePass });
      this.mats.set(key, m);
    }
    return m;
  }

  /** A cylinder from p to q, `px` pixels thick at the orbit target; `overlay` draws it on top. */
  private tube(
    p: V3,
    q: V3,
    colour: string,
    px: number,
    opacity = 1,
    overlay = false,
    shape: BufferGeometry = this.geo.cyl,
  ): void {
    const d = sub(q, p);
    const l = len(d);
    const u = normalize(d);
    if (!u || !(l > 0) || !isFiniteV(p)) return;
    const meshes =
      overlay || opacity >= 1
        ? [this.pool.take(shape, this.mat(overlay ? 'overlay' : 'basic', colour))]
        : this.translucent(shape, 'basic', colour, opacity);
    for (const m of meshes) {
      m.position.set(p.x + d.x / 2, p.y + d.y / 2, p.z + d.z / 2);
      m.quaternion.setFromUnitVectors(UP, new Vector3(u.x, u.y, u.z));
      m.scale.set(1, l, 1);
      if (opacity < 1) m.renderOrder = 2;
      if (overlay) m.renderOrder = 6;
      this.content.add(m);
      this.tubes.push({ obj: m, px });
    }
  }

  /**
   * A translucent closed shape as two meshes, its far faces then its near ones: what three.js
   * draws for a transparent double-sided material. It does that by flipping the material's side
   * and marking it changed, twice a frame, so each frame looked its shader program up twice per
   * object. Both meshes sit at one position, so the transparent sort keeps them in this order.
   */
  private translucent(
    shape: BufferGeometry,
    kind: 'basic' | 'lambert',
    colour: string,
    opacity: number,
  ): Mesh[] {
    return [
      this.pool.take(shape, this.mat(kind, colour, opacity, false, 'back')),
      this.pool.take(shape, this.mat(kind, colour, opacity, false, 'front')),
    ];
  }

  /** A tube made of `n` dashes: one mesh (one draw call, not n). */
  private dashed(p: V3, q: V3, colour: string, px: number, n: number, overlay = false): void {
    let shape = this.dashes.get(n);
    if (!shape) {
      shape = dashedCylinder(this.geo.cyl, n);
      this.dashes.set(n, shape);
    }
    this.tube(p, q, colour, px, 1, overlay, shape);
  }

  /** An arrow from p along unit u, length l, with a cone head; `overlay` draws it on top. */
  private arrow(
    p: V3,
    u: V3,
    l: number,
    colour: string,
    dashedShaft = false,
    overlay = false,
  ): void {
    const neck = add(p, scale(u, l * 0.8));
    if (dashedShaft) this.dashed(p, neck, colour, 2.4, 6, overlay);
    else this.tube(p, neck, colour, 3, 1, overlay);
    const head = this.pool.take(this.geo.cone, this.mat(overlay ? 'overlay' : 'basic', colour));
    if (overlay) head.renderOrder = 6;
    const hl = l * 0.2;
    head.position.set(neck.x + (u.x * hl) / 2, neck.y + (u.y * hl) / 2, neck.z + (u.z * hl) / 2);
    head.quaternion.setFromUnitVectors(UP, new Vector3(u.x, u.y, u.z));
    head.scale.set(hl * 0.32, hl, hl * 0.32);
    this.content.add(head);
  }

  /** A ball of a fixed pixel diameter. */
  private dot(p: V3, colour: string, px: number, overlay = false): Mesh | null {
    if (!isFiniteV(p)) return null;
    const m = this.pool.take(this.geo.ball, this.mat(overlay ? 'overlay' : 'basic', colour));
    m.position.set(p.x, p.y, p.z);
    if (overlay) m.renderOrder = 7;
    this.content.add(m);
    this.screenSized.push({ obj: m, px: px / 2 });
    return m;
  }

  private build(): void {
    const world = this.model;
    const model = this.view;
    if (!world || !model) return;
    this.content.clear();
    this.pool.reset();
    this.screenSized = [];
    this.tubes = [];
    this.tickEnds = [];
    this.labels = [];
    const b = this.viewBounds;
    const o = model.origin;
    // The ray from its unit direction and the view length of one unit of t, both taken from
    // the world direction: a D far shorter than the scene would underflow in view units.
    const { u, perT } = viewRay(world.direction, this.frameW ?? this.bounds);
    const { back, far, tBack, tFar } = rayExtent(o, perT, b);
    const along = (s: number): V3 => add(o, scale(u ?? v3(0, 0, 0), s));
    const at = (t: number): V3 => along(t * perT);
    const hasHit = model.markers.some((m) => m.kind === 'hit');
    const style = caseStyle(model.caseName, hasHit, model.kind);

    // The primitive first, so its translucent surface sorts behind the ray's overlays.
    if (model.plane) this.buildPlane(model, b);
    if (model.sphere) this.buildSphere(model);

    // The ray: solid for t ≥ 0, dashed for t < 0, the [tMin, tMax] window as a wide band.
    if (u && far > 0 && isFiniteV(o)) {
      this.tube(o, along(far), STATE_COLOURS.ray, 2);
      this.dashed(along(-back), o, STATE_COLOURS.ray, 2, 14);
      // The window as view lengths along the ray (tMax = ∞ gives ∞, clamped to the far end).
      const lo = Math.max(model.tMin * perT, -back);
      const hi = Math.min(model.tMax * perT, far);
      if (lo < hi) this.tube(along(lo), along(hi), TERM_COLOURS.t, 7, 0.3);
      const wlabel =
        model.tMax === Infinity
          ? `window [${model.tMin === 0 ? '0' : 'tMin'}, ∞)`
          : 'window [tMin, tMax]';
      if (lo < hi)
        this.labels.push({
          text: wlabel,
          anchor: along(lo + (hi - lo) * 0.62),
          colour: TERM_COLOURS.t,
          cls: 'note',
        });
      else
        this.labels.push({
          text: 'window off view',
          anchor: along(model.tMin > 0 ? far : -back),
          colour: TERM_COLOURS.t,
          cls: 'note',
        });
      // Ticks need t values at both ends of the drawn ray.
      if (Number.isFinite(tBack) && Number.isFinite(tFar))
        this.buildTicks(model, u, at, -tBack, tFar, b);
      this.tickBars.count = this.tickEnds.length;
      if (this.tickEnds.length > 0) this.content.add(this.tickBars);
    }

    // Hits and roots with their normals; a 'miss' marker's normal is a wrong one (dashed, red).
    const ts = formatDistinct(model.markers.map((m) => m.t));
    const nl = normalLength(b) * 0.85;
    model.markers.forEach((m, i) => {
      if (!isFiniteV(m.point)) return;
      const colour =
        m.kind === 'hit'
          ? caseColour(style)
          : m.kind === 'miss'
            ? STATE_COLOURS.miss
            : TERM_COLOURS.t;
      const n = m.normal && normalize(m.normal);
      if (n && m.kind === 'miss') {
        this.arrow(m.point, n, nl, STATE_COLOURS.miss, true, true);
        this.labels.push({
          text: m.label,
          anchor: add(m.point, scale(n, nl)),
          colour,
          cls: 'note',
        });
        return;
      }
      if (m.kind !== 'probe') this.dot(m.point, colour, m.kind === 'hit' ? 13 : 10, true);
      // A label that already states its value ('t = 1.5') gets no second one.
      const withT = Number.isFinite(m.t) && !m.label.includes('=');
      const text = withT ? `${m.label}  t = ${ts[i]}` : m.label;
      this.labels.push({ text, anchor: m.point, colour, cls: 'marker' });
      if (n) {
        // Hit normals on top: they start on a surface and would hide in the window band.
        this.arrow(m.point, n, nl, TERM_COLOURS.n, false, true);
        this.labels.push({
          text: 'normal',
          anchor: add(m.point, scale(n, nl)),
          colour: TERM_COLOURS.n,
          cls: 'note',
        });
      }
    });

    if (model.geometric) this.buildGeometric(model, at);
    this.buildHandles();
  }

  private buildTicks(
    model: ViewModel,
    d: V3,
    at: (t: number) => V3,
    lo: number,
    hi: number,
    b: Bounds,
  ): void {
    // Tick bars across the ray in the plane of the camera's up vector, so that their labels
    // sit below the ray on screen (any perpendicular when the ray points straight up).
    const up = this.camera.up;
    const upPerp = normalize(sub(v3(up.x, up.y, up.z), scale(d, dotV(d, up))));
    const perp = upPerp ?? anyPerpendicular(d);
    if (!perp || !(hi > lo)) return;
    const ticks = niceTicks(lo, hi, 8);
    const step = niceStep(hi - lo, 8);
    const labels = formatTicks(ticks, step);
    const h = b.radius * 0.025;
    // A marker's own label states its t: no tick label right under it.
    const nearMarker = (t: number): boolean =>
      model.markers.some((m) => Math.abs(m.t - t) < step * 0.3);
    ticks.forEach((t, i) => {
      const p = at(t);
      if (isFiniteV(p) && this.tickEnds.length < MAX_TICKS)
        this.tickEnds.push({ p: add(p, scale(perp, -h)), q: add(p, scale(perp, h)) });
      if (t !== 0 && !nearMarker(t))
        this.labels.push({
          text: `t=${labels[i]}`,
          anchor: add(p, scale(perp, -h * 2.2)),
          colour: STATE_COLOURS.ray,
          cls: 'tick',
        });
    });
  }

  private buildPlane(model: ViewModel, b: Bounds): void {
    const plane = model.plane;
    if (!plane) return;
    const n = normalize(plane.normal);
    if (!n || !isFiniteV(plane.point)) return;
    const hit = model.markers.find((m) => m.kind === 'hit');
    // Centred on the hit, large enough to hold P₀ as well.
    const centre = hit && isFiniteV(hit.point) ? hit.point : plane.point;
    const hs = Math.max(b.radius * 0.8, len(sub(plane.point, centre)) * 1.2);
    const q = new Quaternion().setFromUnitVectors(new Vector3(0, 0, 1), new Vector3(n.x, n.y, n.z));
    for (const m of [this.planeSurf, this.planeGrid]) {
      m.position.set(centre.x, centre.y, centre.z);
      m.quaternion.copy(q);
      m.scale.setScalar(hs);
      this.content.add(m);
    }
    this.arrow(plane.point, n, normalLength(b), TERM_COLOURS.n);
    this.dot(plane.point, TERM_COLOURS.P0, 8);
    this.labels.push({
      text: 'plane',
      anchor: add(centre, scale(anyPerpendicular(n) ?? v3(1, 0, 0), hs * 0.9)),
      colour: TERM_COLOURS.P0,
      cls: 'note',
    });
    if (model.kind === 'transform')
      this.labels.push({ text: 'P₀', anchor: plane.point, colour: TERM_COLOURS.P0, cls: 'handle' });
  }

  private buildSphere(model: ViewModel): void {
    const s = model.sphere;
    if (!s || !isFiniteV(s.center) || !(s.radius > 0) || !Number.isFinite(s.radius)) return;
    const group = this.sphereGroup;
    if (model.matrix) group.matrix.fromArray(model.matrix);
    else group.matrix.identity();
    group.matrixWorldNeedsUpdate = true;
    for (const m of [this.sphereBack, this.sphereFront, this.sphereWire]) {
      m.position.set(s.center.x, s.center.y, s.center.z);
      m.scale.setScalar(s.radius);
    }
    this.content.add(group);
    if (!model.matrix) this.dot(s.center, TERM_COLOURS.C, 8);
  }

  private buildGeometric(model: ViewModel, at: (t: number) => V3): void {
    const g = model.geometric;
    const s = model.sphere;
    if (!g || !s || !isFiniteV(g.closest)) return;
    this.dot(g.closest, TERM_COLOURS.t, 9, true);
    this.labels.push({
      text: `closest point t_ca = ${formatDistinct([g.tca])[0]}`,
      anchor: g.closest,
      colour: TERM_COLOURS.t,
      cls: 'marker',
    });
    const c = model.matrix ? null : s.center;
    if (c) {
      this.dashed(g.closest, c, TERM_COLOURS.C, 2, 10);
      this.labels.push({
        text: 'd ⟂ ray',
        anchor: add(g.closest, scale(sub(c, g.closest), 0.5)),
        colour: TERM_COLOURS.C,
        cls: 'note',
      });
    }
    if (g.halfChord !== null && Number.isFinite(g.halfChord) && g.halfChord > 0) {
      const p = at(g.tca - g.halfChord);
      const q = at(g.tca + g.halfChord);
      this.tube(p, q, TERM_COLOURS.r, 5, 0.75);
      this.labels.push({
        text: 'half-chord',
        anchor: add(g.closest, scale(sub(q, g.closest), 0.5)),
        colour: TERM_COLOURS.r,
        cls: 'note',
      });
      if (c) this.dashed(c, q, TERM_COLOURS.r, 2, 10);
    }
  }

  private buildHandles(): void {
    this.handles = [];
    if (!this.view) return;
    const right = this.cameraAxes().right;
    this.handles = handlesFor(this.view, this.viewBounds, right);
  }

  /** Sets each tick bar's instance: from its ends, `r` (view units) thick. */
  private placeTickBars(r: number): void {
    const bars = this.tickBars;
    this.tickEnds.forEach(({ p, q }, i) => {
      const d = sub(q, p);
      const l = len(d);
      const u = normalize(d);
      const ok = u !== null && l > 0 && Number.isFinite(r) && r > 0;
      this.scratch.position.set(p.x + d.x / 2, p.y + d.y / 2, p.z + d.z / 2);
      if (u) this.scratch.quaternion.setFromUnitVectors(UP, new Vector3(u.x, u.y, u.z));
      // A bar that cannot be drawn is scaled to nothing rather than left where it was.
      this.scratch.scale.set(ok ? r : 0, ok ? l : 0, ok ? r : 0);
      this.scratch.updateMatrix();
      bars.setMatrixAt(i, this.scratch.matrix);
    });
    bars.instanceMatrix.needsUpdate = true;
  }

  /** Places handles from the model and the camera (the radius handle sits on the outline). */
  private layoutHandles(): void {
    if (!this.view) return;
    const right = this.cameraAxes().right;
    this.handles = handlesFor(this.view, this.viewBounds, right);
    const camPos = this.camera.position;
    const wpp = (2 * Math.tan(((FOV / 2) * Math.PI) / 180)) / this.height;
    this.handleLabels = [];
    const n = Math.min(this.handles.length, MAX_HANDLES);
    this.halos.count = n;
    this.cores.count = n;
    for (let i = 0; i < n; i++) {
      const h = this.handles[i]!;
      const active = h.id === this.selected || h.id === this.hovered;
      this.scratch.position.set(h.point.x, h.point.y, h.point.z);
      this.scratch.quaternion.identity();
      const r = (active ? 9 : 7) * wpp * camPos.distanceTo(this.scratch.position);
      this.scratch.scale.setScalar(r);
      this.scratch.updateMatrix();
      this.cores.setMatrixAt(i, this.scratch.matrix);
      this.cores.setColorAt(i, this.colourOf(TERM_COLOURS[h.term]));
      this.scratch.scale.setScalar(r * (active ? 1.55 : 1.35));
      this.scratch.updateMatrix();
      this.halos.setMatrixAt(i, this.scratch.matrix);
      this.halos.setColorAt(i, this.colourOf(active ? TERM_COLOURS.O : PAGE_BACKGROUND));
      this.handleLabels.push({
        text: h.label,
        anchor: h.point,
        colour: TERM_COLOURS[h.term],
        cls: 'handle',
        handle: h.id,
      });
    }
    for (const m of [this.halos, this.cores]) {
      m.instanceMatrix.needsUpdate = true;
      if (m.instanceColor) m.instanceColor.needsUpdate = true;
    }
  }

  /** A palette colour as a three.js Color (linear), made once per colour. */
  private colourOf(hex: string): Color {
    let c = this.colours.get(hex);
    if (!c) {
      c = new Color(hexToInt(hex));
      this.colours.set(hex, c);
    }
    return c;
  }
}

/** Hands out meshes in the order asked for, reusing the previous build's (see reset). */
class MeshPool {
  private readonly meshes: Mesh[] = [];
  private used = 0;

  /** Every mesh is free again: the next build takes them from the first. */
  reset(): void {
    this.used = 0;
  }

  /** A mesh of `geometry` and `material` at the origin, unscaled, in the default render order. */
  take(geometry: BufferGeometry, material: Material): Mesh {
    let m = this.meshes[this.used];
    if (!m) {
      m = new Mesh();
      this.meshes.push(m);
    }
    this.used++;
    m.geometry = geometry;
    m.material = material;
    m.position.set(0, 0, 0);
    m.quaternion.identity();
    m.scale.set(1, 1, 1);
    m.renderOrder = 0;
    return m;
  }
}

/**
 * The shared meshes' shapes. Software WebGL shades every vertex on the CPU: there the spheres get
 * fewer facets, within about half a pixel of the true outline at the sizes drawn (the surface
 * at 400 px across: 40 segments miss the circle by 0.6 px; a 14 px handle dot at 12: 0.2 px).
 */
function sceneGeometry(software: boolean) {
  return {
    cyl: new CylinderGeometry(1, 1, 1, 14, 1, false),
    cone: new ConeGeometry(1, 1, 16, 1, false),
    ball: software ? new SphereGeometry(1, 12, 8) : new SphereGeometry(1, 20, 14),
    sphere: software ? new SphereGeometry(1, 40, 26) : new SphereGeometry(1, 56, 36),
    square: new PlaneGeometry(2, 2),
    grid: gridGeometry(8),
    wire: sphereWireGeometry(),
  };
}

/**
 * `n` dashes along the unit cylinder's axis (y from −½ to ½), each 0.55 of its 1/n share, as
 * one geometry: copies of `cyl` squeezed and moved into place.
 */
function dashedCylinder(cyl: BufferGeometry, n: number): BufferGeometry {
  const pos = cyl.getAttribute('position');
  const nor = cyl.getAttribute('normal');
  const index = cyl.getIndex();
  if (!index) throw new Error('dashedCylinder: the cylinder geometry has no index');
  const k = pos.count;
  const positions = new Float32Array(k * 3 * n);
  const normals = new Float32Array(k * 3 * n);
  const indices: number[] = [];
  for (let i = 0; i < n; i++) {
    const centre = -0.5 + (i + 0.275) / n;
    for (let v = 0; v < k; v++) {
      const o = (i * k + v) * 3;
      positions[o] = pos.getX(v);
      positions[o + 1] = centre + pos.getY(v) * (0.55 / n);
      positions[o + 2] = pos.getZ(v);
      normals[o] = nor.getX(v);
      normals[o + 1] = nor.getY(v);
      normals[o + 2] = nor.getZ(v);
    }
    for (let j = 0; j < index.count; j++) indices.push(index.getX(j) + i * k);
  }
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute(positions, 3));
  g.setAttribute('normal', new Float32BufferAttribute(normals, 3));
  g.setIndex(indices);
  return g;
}

/** Grid lines over the square [-1, 1]², n cells a side, in the z = 0 plane. */
function gridGeometry(n: number): BufferGeometry {
  const pos: number[] = [];
  for (let i = 0; i <= n; i++) {
    const u = -1 + (2 * i) / n;
    pos.push(u, -1, 0, u, 1, 0, -1, u, 0, 1, u, 0);
  }
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute(pos, 3));
  return g;
}

/** Unit-sphere guide lines: the equator, two meridians and two latitudes, as line segments. */
function sphereWireGeometry(): BufferGeometry {
  const pos: number[] = [];
  const seg = 64;
  const circle = (f: (a: number) => [number, number, number]): void => {
    for (let i = 0; i < seg; i++) {
      const a0 = (i / seg) * 2 * Math.PI;
      const a1 = ((i + 1) / seg) * 2 * Math.PI;
      pos.push(...f(a0), ...f(a1));
    }
  };
  circle((a) => [Math.cos(a), 0, Math.sin(a)]);
  circle((a) => [Math.cos(a), Math.sin(a), 0]);
  circle((a) => [0, Math.sin(a), Math.cos(a)]);
  for (const y of [-0.6, 0.6]) {
    const rr = Math.sqrt(1 - y * y);
    circle((a) => [rr * Math.cos(a), y, rr * Math.sin(a)]);
  }
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute(pos, 3));
  return g;
}
