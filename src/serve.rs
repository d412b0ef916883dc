//! The live preview server of `render --watch --serve ADDR` (and `animate --watch --serve`):
//!
//! - `/`: a page with the picture and, over it, the last error as a banner; it follows the
//!   server's events by itself (EventSource; the picture is reloaded with a cache-busting query);
//! - `/frame.png`, `/frame.svg`: the last good output;
//! - `/events`: server-sent events, `event: frame` (data: the render's number) after each
//!   re-render, `event: error` (data: the diagnostic, one `data:` line per line) when one fails.
//!
//! It binds to loopback unless given another address (then it warns: anyone who can reach that
//! address sees the pictures). Built on `tiny_http`.

use std::io::Write as _;
use std::net::{IpAddr, SocketAddr, ToSocketAddrs};
use std::sync::{Arc, Condvar, Mutex};
use std::time::Duration;

use facetoon_core::error::{Error, Result};

/// What the server shows.
#[derive(Default)]
struct Shown {
    png: Vec<u8>,
    svg: String,
    /// The last error, cleared by the next good render.
    error: Option<String>,
    /// Number of good renders so far.
    frames: u64,
    /// Number of events so far (renders and errors).
    events: u64,
}

struct Shared {
    shown: Mutex<Shown>,
    changed: Condvar,
}

/// A running preview server.
pub struct Preview {
    shared: Arc<Shared>,
    addr: SocketAddr,
}

/// Parses `--serve` (`HOST:PORT`, `:PORT` or `PORT`; the host defaults to 127.0.0.1).
pub fn parse_addr(spec: &str) -> Result<SocketAddr> {
    let spec = spec.trim();
    let full = if spec.parse::<u16>().is_ok() {
        format!("127.0.0.1:{spec}")
    } else if let Some(port) = spec.strip_prefix(':') {
        format!("127.0.0.1:{port}")
    } else {
        spec.to_string()
    };
    full.to_socket_addrs()
        .ok()
        .and_then(|mut a| a.next())
        .ok_or_else(|| {
            Error::invalid(
                format!("--serve `{spec}` is not an address to listen on"),
                "write HOST:PORT, e.g. --serve 127.0.0.1:8080 (port 0 picks a free one)",
            )
        })
}

impl Preview {
    /// Binds `addr` and serves in the background.
    pub fn start(addr: SocketAddr) -> Result<Preview> {
        let server = tiny_http::Server::http(addr).map_err(|e| {
            Error::invalid(
                format!("cannot serve the preview on {addr}: {e}"),
                "pick another port (or port 0 for any free one)",
            )
        })?;
        let addr = server
            .server_addr()
            .to_ip()
            .ok_or_else(|| Error::invalid_no_hint("the preview server has no IP address"))?;
        if !is_loopback(addr.ip()) {
            eprintln!(
                "warning: the preview is served on {addr}, which is not loopback: anyone who can \
                 reach this address can see it"
            );
        }
        let shared = Arc::new(Shared {
            shown: Mutex::new(Shown::default()),
            changed: Condvar::new(),
        });
        let s = shared.clone();
        std::thread::spawn(move || {
            for req in server.incoming_requests() {
                let s = s.clone();
                std::thread::spawn(move || handle(&s, req));
            }
        });
        Ok(Preview { shared, addr })
    }

    /// The address served (with the port chosen when 0 was asked).
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// A new good picture.
    pub fn frame(&self, png: Vec<u8>, svg: String) {
        let mut g = lock(&self.shared);
        g.png = png;
        g.svg = svg;
        g.error = None;
        g.frames += 1;
        g.events += 1;
        self.shared.changed.notify_all();
    }

    /// A failed re-render: the banner shows `message`; the picture stays.
    pub fn error(&self, message: String) {
        let mut g = lock(&self.shared);
        g.error = Some(message);
        g.events += 1;
        self.shared.changed.notify_all();
    }
}

fn is_loopback(ip: IpAddr) -> bool {
    ip.is_loopback()
}

fn lock(s: &Shared) -> std::sync::MutexGuard<'_, Shown> {
    s.shown.lock().unwrap_or_else(|e| e.into_inner())
}

fn header(k: &str, v: &str) -> tiny_http::Header {
    tiny_http::Header::from_bytes(k.as_bytes(), v.as_bytes()).expect("valid header")
}

fn handle(s: &Shared, req: tiny_http::Request) {
    let path = req.url().split('?').next().unwrap_or("").to_string();
    let reply = |req: tiny_http::Request, body: Vec<u8>, kind: &str| {
        let r = tiny_http::Response::from_data(body)
            .with_header(header("Content-Type", kind))
            .with_header(header("Cache-Control", "no-store"));
        let _ = req.respond(r);
    };
    match path.as_str() {
        "/" | "/index.html" => {
            let g = lock(s);
            let page = page(g.error.as_deref(), g.frames);
            drop(g);
            reply(req, page.into_bytes(), "text/html; charset=utf-8");
        }
        "/frame.png" => {
            let png = lock(s).png.clone();
            reply(req, png, "image/png");
        }
        "/frame.svg" => {
            let svg = lock(s).svg.clone();
            reply(req, svg.into_bytes(), "image/svg+xml");
        }
        "/events" => events(s, req),
        _ => {
            let _ = req.respond(
                tiny_http::Response::from_string(
                    "not found: try /, /frame.png, /frame.svg or /events\n",
                )
                .with_status_code(404),
            );
        }
    }
}

/// One server-sent event; a multi-line message becomes several `data:` lines.
fn sse(event: &str, data: &str) -> String {
    let mut out = format!("event: {event}\n");
    for line in data.lines() {
        out.push_str("data: ");
        out.push_str(line);
        out.push('\n');
    }
    if data.is_empty() {
        out.push_str("data:\n");
    }
    out.push('\n');
    out
}

/// `/events`: the current state at once, then every change, until the client goes away.
fn events(s: &Shared, req: tiny_http::Request) {
    let mut w = req.into_writer();
    let head = "HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: no-store\r\n\
                Connection: close\r\nAccess-Control-Allow-Origin: *\r\n\r\nretry: 500\n\n";
    if w.write_all(head.as_bytes())
        .and_then(|_| w.flush())
        .is_err()
    {
        return;
    }
    let mut seen = 0;
    loop {
        let text = {
            let mut g = lock(s);
            while g.events == seen {
                let (ng, timeout) = s
                    .changed
                    .wait_timeout(g, Duration::from_secs(15))
                    .unwrap_or_else(|e| e.into_inner());
                g = ng;
                if timeout.timed_out() && g.events == seen {
                    break;
                }
            }
            if g.events == seen {
                ": keep-alive\n\n".to_string()
            } else {
                seen = g.events;
                match &g.error {
                    Some(e) => sse("error", e),
                    None => sse("frame", &g.frames.to_string()),
                }
            }
        };
        if w.write_all(text.as_bytes())
            .and_then(|_| w.flush())
            .is_err()
        {
            return;
        }
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The page: the picture, the banner (hidden when there is no error) and the script that
/// follows `/events`.
fn page(error: Option<&str>, frames: u64) -> String {
    let (hidden, text) = match error {
        Some(e) => ("", escape(e)),
        None => ("hidden", String::new()),
    };
    format!(
        r#"<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>facetoon preview</title>
<style>
body {{ margin: 0; background: #eee; font: 14px sans-serif; }}
#stage {{ position: relative; display: inline-block; margin: 12px; }}
#frame {{ display: block; max-width: 96vw; max-height: 92vh; background: #fff; }}
#error {{ position: absolute; left: 0; right: 0; top: 0; margin: 0; padding: 8px 10px;
  background: rgba(176, 0, 32, 0.92); color: #fff; white-space: pre-wrap; font: 13px monospace; }}
#error[hidden] {{ display: none; }}
</style></head>
<body>
<div id="stage">
<img id="frame" alt="the character" src="/frame.png?v={frames}" data-frame="{frames}">
<pre id="error" {hidden}>{text}</pre>
</div>
<script>
const img = document.getElementById('frame');
const banner = document.getElementById('error');
const es = new EventSource('/events');
es.addEventListener('frame', (e) => {{
  img.src = '/frame.png?v=' + encodeURIComponent(e.data);
  img.dataset.frame = e.data;
  banner.hidden = true;
  banner.textContent = '';
}});
es.addEventListener('error', (e) => {{
  if (typeof e.data === 'string') {{
    banner.textContent = e.data;
    banner.hidden = false;
  }}
}});
</script>
</body></html>
"#
    )
}
