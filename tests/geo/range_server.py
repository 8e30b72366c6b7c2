#!/usr/bin/env python3
"""A tiny HTTP server for the tests of Cloud-Optimized GeoTIFF reading over /vsicurl/.

Serves the files of one folder on 127.0.0.1 with HTTP Range requests (python3's
http.server answers every GET with the whole file), and counts the bytes of file bodies it
sends. Usage:

    range_server.py FOLDER PORT_FILE

binds port 0 (the OS chooses), writes the port to PORT_FILE once it listens, then serves
until killed. GET /__bytes__ returns the total body bytes sent for files so far and
GET /__reset__ sets it to 0 (neither is counted). Answers: 200 with the whole file, 206
with one range (bytes=A-B, A-, -N), 416 for a range past the end, 404 for a missing file.
Multi-range requests are answered with the first range only (GDAL asks for one range unless
GDAL_HTTP_MULTIRANGE says otherwise).
"""
import os
import re
import sys
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

ROOT = os.path.abspath(sys.argv[1])
PORT_FILE = sys.argv[2]
LOCK = threading.Lock()
BYTES = [0]
RANGE = re.compile(r"bytes=(\d*)-(\d*)")


class Handler(BaseHTTPRequestHandler):
    protocol_version = "HTTP/1.1"

    def log_message(self, *args):  # quiet
        pass

    def _send_text(self, code, text):
        body = text.encode()
        self.send_response(code)
        self.send_header("Content-Type", "text/plain")
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(body)

    def _file(self):
        name = self.path.split("?", 1)[0].lstrip("/")
        path = os.path.abspath(os.path.join(ROOT, name))
        if not path.startswith(ROOT + os.sep) or not os.path.isfile(path):
            return None
        return path

    def do_HEAD(self):
        self.do_GET()

    def do_GET(self):
        if self.path == "/__bytes__":
            with LOCK:
                return self._send_text(200, str(BYTES[0]))
        if self.path == "/__reset__":
            with LOCK:
                BYTES[0] = 0
            return self._send_text(200, "0")
        path = self._file()
        if path is None:
            return self._send_text(404, "not found")
        size = os.path.getsize(path)
        start, end, code = 0, size - 1, 200
        header = self.headers.get("Range")
        if header:
            m = RANGE.match(header.split(",")[0].strip())
            if m and (m.group(1) or m.group(2)):
                if m.group(1):
                    start = int(m.group(1))
                    end = int(m.group(2)) if m.group(2) else size - 1
                else:
                    start = max(0, size - int(m.group(2)))
                end = min(end, size - 1)
                if start >= size or start > end:
                    self.send_response(416)
                    self.send_header("Content-Range", "bytes */%d" % size)
                    self.send_header("Content-Length", "0")
                    self.end_headers()
                    return
                code = 206
        length = end - start + 1
        self.send_response(code)
        self.send_header("Content-Type", "image/tiff")
        self.send_header("Accept-Ranges", "bytes")
        self.send_header("Content-Length", str(length))
        if code == 206:
            self.send_header("Content-Range", "bytes %d-%d/%d" % (start, end, size))
        self.end_headers()
        if self.command == "HEAD":
            return
        with open(path, "rb") as f:
            f.seek(start)
            data = f.read(length)
        self.wfile.write(data)
        with LOCK:
            BYTES[0] += len(data)


def main():
    server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    server.daemon_threads = True
    tmp = PORT_FILE + ".tmp"
    with open(tmp, "w") as f:
        f.write(str(server.server_address[1]))
    os.replace(tmp, PORT_FILE)
    server.serve_forever()


if __name__ == "__main__":
    main()
