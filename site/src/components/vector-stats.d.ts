// Counted from vectors/rayhit-vectors.json at build time (see vite.config.ts); null if missing.
declare module 'virtual:vector-stats' {
  const stats: { cases: number; sphere: number; plane: number } | null;
  export default stats;
}
