// Worker entry. Module hooks registered in the parent (`node --import tsx`) do not reach worker threads on
// Node 20, so the worker registers tsx itself before loading the TypeScript worker.
const { register } = await import("tsx/esm/api");
register();
await import("./synthetic-worker.ts");
