#!/usr/bin/env python3
"""Serves the web demo (web/demo) on 127.0.0.1: / is the page, /node_modules/ web/node_modules
(three.js), /dist/ the built decoder and loader (<build>/web/dist, or the npm package's folder,
as built in <build>/web/package or installed), /models/ a folder of .swg files.

Usage: serve.py DIST_DIR MODELS_DIR [PORT]   (PORT 0 or absent: a free one)
Prints "serving http://127.0.0.1:PORT/" on its first line, then logs requests to stderr.
"""
import http.server
import os
import sys
import urllib.parse

HERE = os.path.dirname(os.path.abspath(__file__))
WEB = os.path.dirname(HERE)

# What browsers insist on: module scripts need a JavaScript type, streaming compilation of
# WebAssembly needs application/wasm.
MIME_TYPES = {
    ".html": "text/html; charset=utf-8",
    ".js": "text/javascript; charset=utf-8",
    ".mjs": "text/javascript; charset=utf-8",
    ".wasm": "application/wasm",
    ".css": "text/css; charset=utf-8",
    ".json": "application/json",
    ".png": "image/png",
    ".swg": "application/octet-stream",
}


def make_handler(roots):
    """A request handler that maps each URL prefix of `roots` to its folder."""

    class Handler(http.server.SimpleHTTPRequestHandler):
        extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map, **MIME_TYPES}

        def translate_path(self, path):
            path = urllib.parse.unquote(urllib.parse.urlsplit(path).path)
            for prefix, folder in roots:
                if path.startswith(prefix):
                    rest = path[len(prefix):]
                    break
            else:
                return ""
            parts = [p for p in rest.split("/") if p not in ("", ".", "..")]
            return os.path.join(folder, *parts)

        def send_head(self):
            if self.translate_path(self.path) == "":
                self.send_error(404, "outside the demo's folders")
                return None
            return super().send_head()

        def end_headers(self):
            # Rebuilt files must not come from the browser's cache.
            self.send_header("Cache-Control", "no-store")
            super().end_headers()

    return Handler


def main(argv):
    if len(argv) not in (3, 4):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    dist, models = os.path.abspath(argv[1]), os.path.abspath(argv[2])
    port = int(argv[3]) if len(argv) == 4 else 0
    for folder in (dist, models):
        if not os.path.isdir(folder):
            print(f"serve.py: error: {folder}: not a folder", file=sys.stderr)
            return 1
    roots = [
        ("/node_modules/", os.path.join(WEB, "node_modules")),
        ("/dist/", dist),
        ("/models/", models),
        ("/", HERE),
    ]
    server = http.server.ThreadingHTTPServer(("127.0.0.1", port), make_handler(roots))
    print(f"serving http://127.0.0.1:{server.server_address[1]}/", flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
