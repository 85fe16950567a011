package org.uavta.serve;

import java.util.function.IntSupplier;

import io.javalin.http.Context;

/**
 * Who may use the console: the checks every request passes before a route sees it (where it
 * comes from, what it carries) and the credential (the token) that commands, and off this
 * machine every request, need. See docs/api.md, "Who may command the fleet".
 */
final class ConsoleGuard {

    private final String token;
    private final boolean local;
    private final IntSupplier port;

    /**
     * @param token the token
     * @param local whether the console binds this machine only
     * @param port  the port it serves (known once it started)
     */
    ConsoleGuard(String token, boolean local, IntSupplier port) {
        this.token = token;
        this.local = local;
        this.port = port;
    }

    /** A request refused: 401 without the credential, 403 for where it comes from, 415 for a body that is no JSON. */
    static final class Refused extends RuntimeException {
        final int status;

        Refused(int status, String m) {
            super(m);
            this.status = status;
        }
    }

    /** The cookie the printed address sets: same-site, out of the page's scripts' reach. */
    static final String COOKIE = "uavta_token";

    /** What the page may load and whom it may talk to: its own origin, and map tiles as images. */
    static final String CSP = "default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: http: https:;"
            + " connect-src 'self'; frame-ancestors 'none'; base-uri 'none'; form-action 'self'";

    /**
     * Every request: a {@code Host} of this machine when it binds this machine only (no DNS
     * rebinding), no {@code Origin} but its own and no {@code Sec-Fetch-Site} of another site
     * (another page the operator opens, also one on another port of this machine, which counts
     * as the same site), a body only as {@code application/json}. The page gets its
     * Content-Security-Policy, and the printed address ({@code /?token=TOKEN}) sets the token as
     * a cookie.
     */
    void check(Context ctx) {
        String host = ctx.header("Host");
        if (local && (host == null || !ownHost(host))) {
            throw new Refused(403, "Host " + host + " is not this console's (127.0.0.1, localhost or [::1] on port " + port.getAsInt() + ")");
        }
        String origin = ctx.header("Origin");
        if (origin != null && !origin.equalsIgnoreCase("http://" + host)) {
            throw new Refused(403, "a request from " + origin + ", not from this console's page (http://" + host + ")");
        }
        String site = ctx.header("Sec-Fetch-Site");
        if (site != null && !site.equals("same-origin") && !site.equals("none")) {
            throw new Refused(403, "a request from another page (Sec-Fetch-Site: " + site + ")");
        }
        boolean changes = !ctx.method().name().equals("GET") && !ctx.method().name().equals("HEAD") && !ctx.method().name().equals("OPTIONS");
        String type = ctx.header("Content-Type");
        boolean hasBody = ctx.contentLength() > 0 || "chunked".equalsIgnoreCase(ctx.header("Transfer-Encoding"));
        if (changes && hasBody && (type == null || !type.toLowerCase(java.util.Locale.ROOT).startsWith("application/json"))) {
            throw new Refused(415, "a body must be JSON (Content-Type: application/json), got " + (type == null ? "none" : type));
        }
        ctx.header("Content-Security-Policy", CSP);
        ctx.header("X-Content-Type-Options", "nosniff");
        // the address holds the token: it goes to no tile server or other site as a Referer
        ctx.header("Referrer-Policy", "no-referrer");
        if (!ctx.path().startsWith("/api/") && token.equals(ctx.queryParam("token"))) {
            ctx.header("Set-Cookie", COOKIE + "=" + token + "; Path=/; HttpOnly; SameSite=Strict");
        }
    }

    private boolean ownHost(String host) {
        String p = ":" + port.getAsInt();
        return host.equals("127.0.0.1" + p) || host.equals("localhost" + p) || host.equals("[::1]" + p);
    }

    /**
     * The credential: every request off this machine, and every request that changes the
     * operation on it too, carries the token ({@code Authorization: Bearer TOKEN}, the cookie the
     * printed address sets, or {@code ?token=TOKEN}).
     */
    void checkToken(Context ctx) {
        boolean changes = !ctx.method().name().equals("GET") && !ctx.method().name().equals("HEAD");
        if (local && !changes) {
            return;
        }
        String given = ctx.header("Authorization");
        String q = ctx.queryParam("token");
        String cookie = ctx.cookie(COOKIE);
        boolean ok = given != null && given.equals("Bearer " + token) || q != null && q.equals(token) || cookie != null && cookie.equals(token);
        if (!ok) {
            throw new Refused(401, "this console needs its token to " + (changes ? "change the operation" : "answer")
                    + ": open the address printed when it started (/?token=TOKEN), or send Authorization: Bearer TOKEN");
        }
    }
}
