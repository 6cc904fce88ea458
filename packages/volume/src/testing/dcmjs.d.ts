// dcmjs ships no types; the tests use its Part 10 writer only (DicomDict + DicomMetaDictionary).
declare module "dcmjs" {
  export const data: {
    DicomDict: new (meta: Record<string, unknown>) => { dict: Record<string, unknown>; write(): ArrayBuffer };
    DicomMetaDictionary: { denaturalizeDataset(dataset: Record<string, unknown>): Record<string, unknown> };
  };
}
