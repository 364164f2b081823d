// Counted from vectors/rayhit-vectors.json at build time (see vite.config.ts); null if missing.
declare module 'virtual:vector-stats' {
  const stats: {
    cases: number;
    sphere: number;
    plane: number;
    /** The last `npm test` run before this build, per implementation (absent: not run). */
    runs: Partial<
      Record<
        'typescript' | 'glsl' | 'c' | 'rust' | 'python',
        { passed: number; failed: number; at: string }
      >
    >;
  } | null;
  export default stats;
}
