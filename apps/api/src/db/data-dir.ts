// DATA_DIR holds the embedded database (the tool's private keys and every student's answers among it), its Unix
// socket, and the data set caches. Only the OS user that runs VolumeVisual may read it: the folder and every folder
// in it 0700, every file 0600. main.ts sets the umask for what this process writes from now on; this fixes what an
// older version (or a process with a looser umask, such as the embedded database's own files) wrote before.
import { chmodSync, lstatSync, mkdirSync, readdirSync } from "node:fs";
import { join } from "node:path";

const GROUP_OR_OTHER = 0o077;

/** Makes `dir` (if missing) and takes every permission of group and others off it and all that is in it. */
export function secureDataDir(dir: string): { fixed: number } {
  mkdirSync(dir, { recursive: true, mode: 0o700 });
  let fixed = 0;
  const visit = (path: string) => {
    const st = lstatSync(path);
    if (st.isSymbolicLink()) return; // its target is not ours to change
    if (st.mode & GROUP_OR_OTHER) {
      chmodSync(path, st.mode & 0o700 & ~GROUP_OR_OTHER);
      fixed++;
    }
    if (st.isDirectory()) for (const name of readdirSync(path)) visit(join(path, name));
  };
  visit(dir);
  return { fixed };
}
