// Drag and drop anywhere on the study workspace: while files are dragged over the page a drop target covers it,
// and a drop opens them through the local panel store (folders are walked with the entries API). The target says
// what fits (the memory limit in force) before anything is read.
import { useEffect, useState } from "react";
import { useStore } from "zustand";
import { describeLimit } from "./local-limit.ts";
import type { LocalPanelStore } from "./local-store.ts";

const hasFiles = (e: DragEvent) => [...(e.dataTransfer?.types ?? [])].includes("Files");

type Entry = FileSystemEntry;

async function filesOf(entry: Entry): Promise<File[]> {
  if (entry.isFile)
    return new Promise((resolve, reject) => {
      (entry as FileSystemFileEntry).file((f) => resolve([f]), reject);
    });
  const reader = (entry as FileSystemDirectoryEntry).createReader();
  const out: File[] = [];
  for (;;) {
    const batch = await new Promise<FileSystemEntry[]>((resolve, reject) => reader.readEntries(resolve, reject));
    if (batch.length === 0) break;
    for (const child of batch) out.push(...(await filesOf(child)));
  }
  return out;
}

/** The dropped files, folders walked (webkitGetAsEntry), plain files where the browser gives no entries. */
export async function droppedFiles(data: DataTransfer): Promise<File[]> {
  const entries = [...data.items]
    .map((i) => (typeof i.webkitGetAsEntry === "function" ? i.webkitGetAsEntry() : null))
    .filter((e): e is Entry => e !== null);
  if (entries.length === 0 || !entries.some((e) => e.isDirectory)) return [...data.files];
  const all: File[] = [];
  for (const e of entries) all.push(...(await filesOf(e)));
  return all;
}

export function LocalDropZone({ store }: { store: LocalPanelStore }) {
  const [over, setOver] = useState(false);
  const maxBytes = useStore(store, (s) => s.maxBytes);
  useEffect(() => {
    let depth = 0;
    const enter = (e: DragEvent) => {
      if (!hasFiles(e)) return;
      e.preventDefault();
      depth++;
      setOver(true);
    };
    const overEvent = (e: DragEvent) => {
      if (!hasFiles(e)) return;
      e.preventDefault();
      if (e.dataTransfer) e.dataTransfer.dropEffect = "copy";
    };
    const leave = (e: DragEvent) => {
      if (!hasFiles(e)) return;
      depth = Math.max(0, depth - 1);
      if (depth === 0) setOver(false);
    };
    const drop = (e: DragEvent) => {
      if (!hasFiles(e) || !e.dataTransfer) return;
      e.preventDefault();
      depth = 0;
      setOver(false);
      const data = e.dataTransfer;
      void droppedFiles(data).then((files) => store.getState().open(files));
    };
    window.addEventListener("dragenter", enter);
    window.addEventListener("dragover", overEvent);
    window.addEventListener("dragleave", leave);
    window.addEventListener("drop", drop);
    return () => {
      window.removeEventListener("dragenter", enter);
      window.removeEventListener("dragover", overEvent);
      window.removeEventListener("dragleave", leave);
      window.removeEventListener("drop", drop);
    };
  }, [store]);
  if (!over) return null;
  return (
    <div className="vv-local-drop" role="presentation">
      <div className="vv-local-drop__text">
        <p>Drop to open your volume in this browser. Nothing is uploaded.</p>
        <p className="vv-local-drop__limit">Up to {describeLimit(maxBytes)}; larger volumes can be downsampled.</p>
      </div>
    </div>
  );
}
