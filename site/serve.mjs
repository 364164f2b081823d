// A zero-dependency static server for the built page (site/dist), bound to 127.0.0.1.
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

// RAYHIT_DIST (relative to site/, as in vite.config.ts) serves another build directory.
const root = fileURLToPath(new URL(`./${process.env.RAYHIT_DIST ?? 'dist'}/`, import.meta.url));
const host = '127.0.0.1';
const port = Number(process.env.PORT ?? 4173);

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.webp': 'image/webp',
  '.ico': 'image/x-icon',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.wasm': 'application/wasm',
  '.txt': 'text/plain; charset=utf-8',
  '.glsl': 'text/plain; charset=utf-8',
};

if (!Number.isInteger(port) || port < 0 || port > 65535) {
  console.error(`serve: PORT must be an integer 0…65535, got ${JSON.stringify(process.env.PORT)}`);
  process.exit(2);
}

try {
  await stat(join(root, 'index.html'));
} catch {
  console.error(`serve: ${join(root, 'index.html')} is missing; run \`npm run build\` first.`);
  process.exit(1);
}

// Vite writes every built asset as assets/<name>-<hash>.<ext>, the hash taken from its content:
// a file of that name never changes, so it may be kept and reused without asking again. That is
// what lets the page work offline once loaded: the preview's CPU fallback starts its Worker
// only when needed, and the Worker's script request (fetched ahead by site/src/lazy/offline.ts)
// must then be answered by the HTTP cache without a revalidation. Everything else (index.html,
// which names the current hashes) is revalidated on every use.
const HASHED_ASSET = /^assets\/[^/]+-[\w-]{8}\.[a-z0-9]+$/;
const IMMUTABLE = 'public, max-age=31536000, immutable';

/** Maps a URL path to a file under root, or null when it would leave root or is malformed. */
function resolvePath(urlPath) {
  let decoded;
  try {
    decoded = decodeURIComponent(urlPath);
  } catch {
    return null;
  }
  if (decoded.includes('\0')) return null;
  const file = normalize(join(root, decoded.endsWith('/') ? decoded + 'index.html' : decoded));
  return file.startsWith(root) || file + sep === root ? file : null;
}

const server = createServer(async (req, res) => {
  if (req.method !== 'GET' && req.method !== 'HEAD') {
    res.writeHead(405, { Allow: 'GET, HEAD' }).end();
    return;
  }
  const urlPath = (req.url ?? '/').split(/[?#]/, 1)[0] ?? '/';
  const file = resolvePath(urlPath);
  if (file === null) {
    res.writeHead(400, { 'Content-Type': 'text/plain; charset=utf-8' }).end('Bad request\n');
    return;
  }
  try {
    const info = await stat(file);
    if (!info.isFile()) throw new Error('not a file');
    const body = await readFile(file);
    res.writeHead(200, {
      'Content-Type': MIME[extname(file).toLowerCase()] ?? 'application/octet-stream',
      'Content-Length': body.length,
      'X-Content-Type-Options': 'nosniff',
      'Cache-Control': HASHED_ASSET.test(file.slice(root.length).split(sep).join('/'))
        ? IMMUTABLE
        : 'no-cache',
    });
    res.end(req.method === 'HEAD' ? undefined : body);
  } catch {
    res.writeHead(404, { 'Content-Type': 'text/plain; charset=utf-8' }).end('Not found\n');
  }
});

server.on('error', (err) => {
  if (err.code === 'EADDRINUSE') {
    console.error(
      `serve: port ${port} on ${host} is already in use. Stop the other server or run with PORT=<free port>.`,
    );
  } else {
    console.error(`serve: ${err.message}`);
  }
  process.exit(1);
});

server.listen(port, host, () => {
  const address = server.address();
  const actual = typeof address === 'object' && address ? address.port : port;
  console.log(`rayhit is served at http://${host}:${actual}/  (Ctrl+C to stop)`);
});
