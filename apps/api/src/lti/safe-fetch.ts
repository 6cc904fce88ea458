// Fetching a URL that someone outside gave the server (dynamic registration's `openid_configuration` and the
// registration endpoint the configuration names), without letting them point it at this machine or its network:
// only public addresses (unless LTI_ALLOW_PRIVATE_URLS=on, for an LMS on a developer's machine), https in
// production, a time limit for the whole exchange and a size limit for the reply, and no redirects. The host name is
// resolved once, every address it has is checked, and the connection goes to a checked address (the resolver
// `lookup` below is the one the socket uses), so a name that resolves to a public address for the check and to a
// private one for the connection (DNS rebinding) gains nothing.
import { lookup as dnsLookup, type LookupAddress } from "node:dns";
import { request as httpRequest, type IncomingMessage } from "node:http";
import { request as httpsRequest } from "node:https";
import { BlockList, isIP, type LookupFunction } from "node:net";

export interface FetchPolicy {
  /** Loopback, link-local and private addresses too (development and tests only). */
  allowPrivate: boolean;
  /** Plain http too (everywhere but production). */
  allowHttp: boolean;
  /** The whole exchange: connection, request, reply. */
  timeoutMs: number;
  /** The reply body; a longer one is cut off and refused. */
  maxBytes: number;
}

export interface GuardedResponse {
  status: number;
  ok: boolean;
  text: string;
}

export class UnsafeFetchError extends Error {
  override name = "UnsafeFetchError";
}

/** Addresses no request of ours may reach unless private ones are allowed (IANA special-purpose registries). */
const BLOCKED = new BlockList();
for (const [net, bits] of [
  ["0.0.0.0", 8], // "this network"
  ["10.0.0.0", 8], // private
  ["100.64.0.0", 10], // carrier-grade NAT
  ["127.0.0.0", 8], // loopback
  ["169.254.0.0", 16], // link-local, cloud metadata services
  ["172.16.0.0", 12], // private
  ["192.0.0.0", 24], // IETF protocol assignments
  ["192.0.2.0", 24], // documentation
  ["192.168.0.0", 16], // private
  ["198.18.0.0", 15], // benchmarking
  ["198.51.100.0", 24], // documentation
  ["203.0.113.0", 24], // documentation
  ["224.0.0.0", 4], // multicast
  ["240.0.0.0", 4], // reserved, broadcast
] as const)
  BLOCKED.addSubnet(net, bits, "ipv4");
for (const [net, bits] of [
  ["::", 128], // unspecified
  ["::1", 128], // loopback
  ["64:ff9b:1::", 48], // local-use NAT64
  ["100::", 64], // discard-only
  ["2001:db8::", 32], // documentation
  ["fc00::", 7], // unique local
  ["fe80::", 10], // link-local
  ["fec0::", 10], // site-local (deprecated)
  ["ff00::", 8], // multicast
] as const)
  BLOCKED.addSubnet(net, bits, "ipv6");

/** The IPv4 address that NAT64 (64:ff9b::/96) or 6to4 (2002::/16) carries inside an IPv6 one, if any. */
function embeddedIpv4(address: string): string | null {
  const groups = expandIpv6(address);
  if (!groups) return null;
  const v4 = (hi: number, lo: number) => `${hi >> 8}.${hi & 255}.${lo >> 8}.${lo & 255}`;
  if (groups[0] === 0x64 && groups[1] === 0xff9b && groups.slice(2, 6).every((g) => g === 0))
    return v4(groups[6]!, groups[7]!);
  if (groups[0] === 0x2002) return v4(groups[1]!, groups[2]!);
  return null;
}

function expandIpv6(address: string): number[] | null {
  if (isIP(address) !== 6 || address.includes(".")) return null;
  const [head = "", tail] = address.split("::");
  const parse = (s: string) => (s ? s.split(":").map((g) => parseInt(g, 16)) : []);
  const h = parse(head);
  const t = tail === undefined ? [] : parse(tail);
  const groups = tail === undefined ? h : [...h, ...Array<number>(8 - h.length - t.length).fill(0), ...t];
  return groups.length === 8 ? groups : null;
}

/** Whether an IP address is one only this machine or its own network should reach. */
export function isPrivateAddress(address: string): boolean {
  const family = isIP(address);
  if (family === 0) return true; // not an address at all: refuse rather than guess
  if (BLOCKED.check(address, family === 4 ? "ipv4" : "ipv6")) return true;
  const inner = family === 6 ? embeddedIpv4(address) : null;
  return inner !== null && BLOCKED.check(inner, "ipv4");
}

/** Why this URL may not be fetched under the policy, or null when it may (before any name is resolved). */
export function urlProblem(url: string, policy: Pick<FetchPolicy, "allowHttp" | "allowPrivate">): string | null {
  if (!URL.canParse(url)) return "it is not a URL";
  const u = new URL(url);
  if (u.protocol !== "https:" && !(policy.allowHttp && u.protocol === "http:"))
    return policy.allowHttp ? "only http and https URLs can be fetched" : "only https URLs are accepted";
  if (u.username || u.password) return "URLs with credentials in them are not accepted";
  const host = u.hostname.replace(/^\[|\]$/g, "");
  if (!policy.allowPrivate && isIP(host) !== 0 && isPrivateAddress(host))
    return `${host} is a loopback, link-local or private address`;
  if (!policy.allowPrivate && (host === "localhost" || host.endsWith(".localhost"))) return `${host} is this machine`;
  return null;
}

type Resolve = (
  hostname: string,
  options: { all: true; family: number },
  callback: (err: NodeJS.ErrnoException | null, addresses: LookupAddress[]) => void,
) => void;

/**
 * A resolver for the socket that answers only with checked addresses, and refuses the name when any of its
 * addresses is private (a name with one public and one private address could otherwise land on either).
 */
export function guardedLookup(allowPrivate: boolean, resolve: Resolve = dnsLookup): LookupFunction {
  return (hostname, options, callback) => {
    const family = options.family === "IPv4" ? 4 : options.family === "IPv6" ? 6 : (options.family ?? 0);
    resolve(hostname, { all: true, family }, (err, addresses) => {
      if (err) return callback(err, "", 0);
      if (addresses.length === 0) return callback(new UnsafeFetchError(`${hostname} has no address`), "", 0);
      const bad = allowPrivate ? undefined : addresses.find((a) => isPrivateAddress(a.address));
      if (bad)
        return callback(
          new UnsafeFetchError(`${hostname} resolves to ${bad.address}, a loopback, link-local or private address`),
          "",
          0,
        );
      if (options.all) return (callback as unknown as (e: null, a: LookupAddress[]) => void)(null, addresses);
      const first = addresses[0]!;
      callback(null, first.address, first.family);
    });
  };
}

/**
 * One request under the policy. Resolves with the status and the body as text (redirects are not followed: a 3xx
 * comes back as it is); rejects with an UnsafeFetchError when the URL, an address, the time or the size is refused,
 * and with the network's error otherwise.
 */
export function guardedFetch(
  url: string,
  init: { method?: "GET" | "POST"; headers?: Record<string, string>; body?: string },
  policy: FetchPolicy,
): Promise<GuardedResponse> {
  const problem = urlProblem(url, policy);
  if (problem) return Promise.reject(new UnsafeFetchError(`${url} cannot be fetched: ${problem}`));
  const u = new URL(url);
  const send = u.protocol === "https:" ? httpsRequest : httpRequest;
  const literal = u.hostname.replace(/^\[|\]$/g, "");
  return new Promise<GuardedResponse>((resolve, reject) => {
    let settled = false;
    const finish = (err: Error | null, value?: GuardedResponse) => {
      if (settled) return;
      settled = true;
      clearTimeout(timer);
      if (err) {
        req.destroy();
        reject(err);
      } else resolve(value!);
    };
    const req = send(
      u,
      {
        method: init.method ?? "GET",
        headers: {
          ...init.headers,
          ...(init.body !== undefined && { "content-length": String(Buffer.byteLength(init.body)) }),
        },
        // An address literal has nothing to resolve (urlProblem checked it); a name is resolved and checked here.
        ...(isIP(literal) === 0 && { lookup: guardedLookup(policy.allowPrivate) }),
        agent: false,
      },
      (res: IncomingMessage) => {
        const declared = Number(res.headers["content-length"]);
        if (declared > policy.maxBytes)
          return finish(
            new UnsafeFetchError(`${url} answered with ${declared} bytes; at most ${policy.maxBytes} are read`),
          );
        const chunks: Buffer[] = [];
        let size = 0;
        res.on("data", (chunk: Buffer) => {
          size += chunk.length;
          if (size > policy.maxBytes)
            finish(new UnsafeFetchError(`${url} answered with more than ${policy.maxBytes} bytes`));
          else chunks.push(chunk);
        });
        res.on("end", () => {
          const status = res.statusCode ?? 0;
          finish(null, { status, ok: status >= 200 && status < 300, text: Buffer.concat(chunks).toString("utf8") });
        });
        res.on("error", (err) => finish(err));
      },
    );
    const timer = setTimeout(
      () => finish(new UnsafeFetchError(`${url} did not answer within ${policy.timeoutMs / 1000} s`)),
      policy.timeoutMs,
    );
    req.on("error", (err) => finish(err));
    req.end(init.body);
  });
}
