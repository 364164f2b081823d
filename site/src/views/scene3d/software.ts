// Whether this browser draws WebGL on the CPU (SwiftShader, Mesa's llvmpipe, Windows' Basic Render Driver):
// Chromium falls back to SwiftShader with no usable GPU, and headless CI runs it too.

const SOFTWARE = /swiftshader|llvmpipe|softpipe|software|basic render/i;

let known: boolean | null = null;

/** The WebGL renderer's name, from a context that is released right after (null without WebGL 2). */
function rendererName(doc: Document): string | null {
  const gl = doc.createElement('canvas').getContext('webgl2');
  if (!gl) return null;
  // Chromium names the real renderer only through the debug extension; Firefox in RENDERER.
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER) ?? '');
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return name;
}

/**
 * True when WebGL runs in software. Asked once per page (a probe context costs ~15 ms on
 * SwiftShader), before the first view creates its own context.
 */
export function softwareWebGL(doc: Document): boolean {
  known ??= SOFTWARE.test(rendererName(doc) ?? '');
  return known;
}
