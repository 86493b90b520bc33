"""Who may connect to the console and who may steer it: tokens, roles and the Origin rule.

Every HTTP request and websocket handshake is decided here before viser serves anything:

- **Origin**: a websocket handshake whose `Origin` is not the console's own address (or one the
  operator listed with `--allow-origin`) is refused, so no other web page can drive the console.
- **Tokens** (Jupyter style): required whenever the server binds a non-loopback address, or when
  asked for on loopback. A token comes as the `token` query parameter (the printed URL) or as the
  cookie the page then keeps; comparisons are constant-time and tokens are never logged.
- **Roles**: the operator token steers; the observer token only watches. With `single_operator`
  only one operator tab (the holder) steers at a time; the others watch until it hands over.
"""

from __future__ import annotations

import hmac
import http
import http.cookies
import ipaddress
import secrets
import threading
import weakref
from collections.abc import Iterable
from dataclasses import dataclass
from urllib.parse import parse_qs, urlsplit

from websockets.asyncio.server import ServerConnection
from websockets.datastructures import Headers
from websockets.http11 import Request, Response

from cdm_console.console.viser_hooks import ViserResponse

OPERATOR, OBSERVER, WAITING = "operator", "observer", "waiting"
"""Roles: steers / watches (observer token) / watches until handed control (single-operator mode)."""
LOOPBACK_NAMES = ("localhost", "127.0.0.1", "[::1]")

REFUSAL_PAGE = """<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>cdm-console: access token needed</title></head>
<body style="font-family: sans-serif; max-width: 40em; margin: 4em auto">
<h1>This console needs its access token</h1>
<p>Open the address that <code>cdm-console serve</code> printed (it ends in <code>?token=...</code>),
or ask the operator for an observer link.</p>
</body></html>
"""


def is_loopback(host: str) -> bool:
    """Whether binding `host` keeps the console private to this machine."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def url_host(host: str) -> str:
    """`host` as it is written in a URL (an IPv6 address in brackets)."""
    return f"[{host}]" if ":" in host and not host.startswith("[") else host


def normalised_origin(origin: str) -> str:
    """`scheme://host:port` in lower case, the form the Origin rule compares; ValueError if not an origin."""
    parts = urlsplit(origin.strip().rstrip("/").lower())
    if parts.scheme not in ("http", "https") or not parts.hostname or parts.path or parts.query:
        raise ValueError(f"{origin!r} is not an origin (expected scheme://host[:port], e.g. https://rig.example:8080)")
    port = parts.port or (443 if parts.scheme == "https" else 80)
    return f"{parts.scheme}://{url_host(parts.hostname)}:{port}"


def token_matches(given: str, expected: str) -> bool:
    """Constant-time comparison of two tokens."""
    return hmac.compare_digest(given.encode(), expected.encode())


@dataclass(frozen=True)
class Grant:
    """What a connection was let in as: the role its token gives, where it comes from, which token generation."""

    role: str
    address: str
    generation: int


class AccessControl:
    """The console's access rules, its tokens and the role of every connected client."""

    def __init__(
        self,
        host: str,
        *,
        token: str | None = None,
        observer_token: str | None = None,
        require_token: bool = False,
        allowed_origins: Iterable[str] = (),
        single_operator: bool = False,
    ) -> None:
        self.host = host
        self.port = 0
        """The port actually bound (set by the app once the server is up)."""
        self.required = require_token or bool(token) or bool(observer_token) or not is_loopback(host)
        self.single_operator = single_operator
        self.allowed_origins = frozenset(normalised_origin(o) for o in allowed_origins)
        if token and observer_token and token_matches(token, observer_token):
            raise ValueError("the observer token must differ from the operator token")
        self._tokens: dict[str, str] = {}
        if self.required:
            self._tokens = {OPERATOR: token or secrets.token_urlsafe(24),
                            OBSERVER: observer_token or secrets.token_urlsafe(24)}
        self._generation = 0
        self._lock = threading.Lock()
        self._grants: weakref.WeakKeyDictionary[ServerConnection, Grant] = weakref.WeakKeyDictionary()
        self.holder: int | None = None
        """single-operator mode: the client that steers (None: the next operator tab to connect)."""

    # ----------------------------------------------------------------- tokens and links

    @property
    def cookie_name(self) -> str:
        """The cookie a page keeps its token in (one per port: two consoles on one host do not clash)."""
        return f"cdm-console-token-{self.port}"

    def link(self, role: str, host: str | None = None) -> str:
        """The URL to hand out for `role` (with its token when tokens are required)."""
        address = url_host(host or ("127.0.0.1" if self.host in ("0.0.0.0", "::") else self.host))
        base = f"http://{address}:{self.port}/"
        return f"{base}?token={self._tokens[role]}" if self.required else base

    def rotate(self) -> int:
        """New operator and observer tokens; returns the generation whose connections are now revoked."""
        if not self.required:
            raise ValueError("this console uses no tokens (loopback without --require-token): nothing to rotate")
        with self._lock:
            self._tokens = {OPERATOR: secrets.token_urlsafe(24), OBSERVER: secrets.token_urlsafe(24)}
            self._generation += 1
            return self._generation - 1

    def revoked(self, connection: ServerConnection | None) -> bool:
        """Whether a connection was let in with tokens that were rotated since."""
        grant = None if connection is None else self._grants.get(connection)
        return grant is not None and grant.generation < self._generation

    def renew(self, connection: ServerConnection | None) -> None:
        """Keep a connection across a rotation (the operator tab that rotated)."""
        grant = None if connection is None else self._grants.get(connection)
        if grant is not None and connection is not None:
            self._grants[connection] = Grant(grant.role, grant.address, self._generation)

    # ----------------------------------------------------------------- deciding requests

    def decide(self, connection: ServerConnection, request: Request, viser_response: ViserResponse) -> Response | None:
        """Refuse a foreign Origin or a missing/wrong token before anything is served; remember the role."""
        websocket = request.headers.get("Upgrade", "").lower() == "websocket"
        if websocket and not self.origin_allowed(request.headers.get("Origin"), request.headers.get("Host")):
            return connection.respond(http.HTTPStatus.FORBIDDEN, "cdm-console: connections from this page's "
                                      "origin are refused (see --allow-origin)\n")
        role, from_query = self._role_of(request)
        if role is None:
            if websocket:
                return connection.respond(http.HTTPStatus.FORBIDDEN, "cdm-console: a valid access token is required\n")
            body = REFUSAL_PAGE.encode()
            headers = Headers({"Content-Type": "text/html; charset=utf-8", "Content-Length": str(len(body))})
            return Response(http.HTTPStatus.FORBIDDEN, "Forbidden", headers, body)
        if websocket:
            self._grants[connection] = Grant(role, _address(connection), self._generation)
            return None
        response = viser_response()
        if response is not None and from_query:
            token = self._tokens[role]
            response.headers["Set-Cookie"] = f"{self.cookie_name}={token}; Path=/; HttpOnly; SameSite=Strict"
        return response

    def origin_allowed(self, origin: str | None, host_header: str | None) -> bool:
        """The Origin rule: no Origin (not a browser), a listed origin, or the console's own address.

        On loopback the own address is a loopback name with this port (a page served from any
        other name, even one that resolves to 127.0.0.1, is foreign); off loopback it is the
        address the browser used to reach the console (the Host header), which the token guards.
        """
        if origin is None:
            return True
        try:
            normal = normalised_origin(origin)
        except ValueError:
            return False
        if normal in self.allowed_origins:
            return True
        if is_loopback(self.host):
            names = {*LOOPBACK_NAMES, url_host(self.host)}
            return any(normal == f"{scheme}://{name}:{self.port}" for name in names for scheme in ("http", "https"))
        return host_header is not None and urlsplit(normal).netloc == host_header.strip().lower()

    def _role_of(self, request: Request) -> tuple[str | None, bool]:
        """The role a request's token gives (None: no valid token) and whether it came in the query."""
        if not self.required:
            return OPERATOR, False
        query = parse_qs(urlsplit(request.path).query).get("token", [])
        if query:
            return self._match(query[0]), True
        return self._match(_cookie(request, self.cookie_name)), False

    def _match(self, given: str | None) -> str | None:
        with self._lock:
            tokens = dict(self._tokens)
        matches = [role for role, token in tokens.items() if token_matches(given or "", token)]
        return matches[0] if given and matches else None

    # ----------------------------------------------------------------- roles of connected clients

    def grant(self, connection: ServerConnection | None) -> Grant | None:
        """How a connection was let in (None: unknown, e.g. already closed)."""
        return None if connection is None else self._grants.get(connection)

    def role(self, client_id: int, connection: ServerConnection | None) -> str | None:
        """The client's current role: operator (steers), observer, waiting (single-operator), None (unknown)."""
        grant = self.grant(connection)
        if grant is None or grant.generation < self._generation:
            return None
        if grant.role == OPERATOR and self.single_operator and self.holder != client_id:
            return WAITING
        return grant.role

    def claim(self, client_id: int, connection: ServerConnection | None) -> bool:
        """single-operator mode: an operator tab that connects steers if nobody does; True if it now holds control."""
        grant = self.grant(connection)
        if self.single_operator and self.holder is None and grant is not None and grant.role == OPERATOR:
            self.holder = client_id
        return self.holder == client_id


def _cookie(request: Request, name: str) -> str | None:
    try:
        jar = http.cookies.SimpleCookie(request.headers.get("Cookie", ""))
    except http.cookies.CookieError:
        return None
    morsel = jar.get(name)
    return None if morsel is None else morsel.value


def _address(connection: ServerConnection) -> str:
    remote = connection.remote_address
    return str(remote[0]) if isinstance(remote, tuple) and remote else "unknown"
