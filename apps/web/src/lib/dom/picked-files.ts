// Files a person picked with a file or folder input: a folder pick gives each file its path inside the folder
// (`webkitRelativePath`, "series/IM0001.dcm"), which the browser's own volumes and the share upload both read, to
// name a file and the pick as a whole.

/** The name a picked file goes by: its path inside the picked folder, else its name. */
export const pickedName = (f: File): string =>
  (f as File & { webkitRelativePath?: string }).webkitRelativePath || f.name;

/** The picked folder's name, or null when the files were picked one by one. */
export function pickedFolder(files: readonly File[]): string | null {
  const path = files[0] ? pickedName(files[0]) : "";
  return path.includes("/") ? path.split("/")[0]! : null;
}
