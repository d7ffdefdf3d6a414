// The Studio's front end: built into dist/, which `knowteam studio` serves. No CDN: everything
// comes from npm at build time.
export default {
  base: "./",
  build: { outDir: "dist", emptyOutDir: true, sourcemap: false },
};
