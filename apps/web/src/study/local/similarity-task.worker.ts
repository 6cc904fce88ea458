// One similarity-map task at a time (packages/volume runSimilarityTask), for the pool in similarity-runner.ts.
import { runSimilarityTask, type SimilarityTask } from "@volumevisual/volume";

const scope = self as unknown as {
  postMessage(message: unknown, transfer?: Transferable[]): void;
  onmessage: ((e: MessageEvent<{ id: number; task: SimilarityTask }>) => void) | null;
};

scope.onmessage = (event) => {
  const { id, task } = event.data;
  try {
    const result = runSimilarityTask(task);
    const transfer =
      result.kind === "fields" &&
      !(typeof SharedArrayBuffer !== "undefined" && result.bins.buffer instanceof SharedArrayBuffer)
        ? [result.bins.buffer]
        : [];
    scope.postMessage({ id, result }, transfer);
  } catch (err) {
    scope.postMessage({ id, error: err instanceof Error ? err.message : String(err) });
  }
};
