// The editor's unsaved draft kept in this tab (sessionStorage) until the server has it, so that a reload, a
// crash of the page or a lost connection loses nothing typed: the next load of the editor puts it back and saves
// it (draft-store.ts). sessionStorage rather than localStorage: another tab on the same quiz keeps its own copy,
// and the server's optimistic concurrency (baseUpdatedAt) decides between them.
import { z } from "zod";

export interface BackedUpDraft {
  draft: Record<string, unknown>;
  /** The server's draftUpdatedAt the change was made on. */
  baseUpdatedAt: string;
}

export interface DraftBackup {
  read(): BackedUpDraft | null;
  write(backup: BackedUpDraft): void;
  clear(): void;
}

const BackupSchema = z.object({ draft: z.record(z.string(), z.unknown()), baseUpdatedAt: z.string() });

/** One key per quiz; storage that is full, off or broken only costs the backup, never a save. */
export function sessionDraftBackup(quizId: string, storage: Storage | null = safeSessionStorage()): DraftBackup {
  const key = `vv:unsaved-draft:${quizId}`;
  return {
    read() {
      try {
        const parsed = BackupSchema.safeParse(JSON.parse(storage?.getItem(key) ?? "null"));
        return parsed.success ? parsed.data : null;
      } catch {
        return null;
      }
    },
    write(backup) {
      try {
        storage?.setItem(key, JSON.stringify(backup));
      } catch {
        // Quota or privacy mode: the copy in memory and the server's are what count.
      }
    },
    clear() {
      try {
        storage?.removeItem(key);
      } catch {
        // As above.
      }
    },
  };
}

function safeSessionStorage(): Storage | null {
  try {
    return typeof sessionStorage === "undefined" ? null : sessionStorage;
  } catch {
    return null;
  }
}

/** A backup in memory (tests). */
export function memoryDraftBackup(initial: BackedUpDraft | null = null): DraftBackup & { data: BackedUpDraft | null } {
  const box = {
    data: initial,
    read: () => (box.data ? structuredClone(box.data) : null),
    write: (b: BackedUpDraft) => void (box.data = structuredClone(b)),
    clear: () => void (box.data = null),
  };
  return box;
}
