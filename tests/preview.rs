//! The live preview page in a real browser (issue 8 item 7): `render --watch --serve` on a
//! free port, the page opened in headless Chromium (driven through the DevTools protocol), a
//! template edited: the page's picture changes (its pixels, read back from the page); a broken
//! save: the error banner appears over the last good picture; fixed: the banner goes.
//!
//! Without Chromium the test says SKIPPED, unless `CI` is set: then it fails (`.ci/run`
//! installs Debian's `chromium`). `FACETOON_CHROMIUM` names another browser binary.

use std::io::{BufRead, Read, Write};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

struct Kill(Child);

impl Drop for Kill {
    fn drop(&mut self) {
        self.0.kill().ok();
        self.0.wait().ok();
    }
}

fn copy_template(name: &str, root: &Path) -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("templates")
        .join(name);
    let dst = root.join(name);
    std::fs::create_dir_all(&dst).unwrap();
    for f in ["template.ron", "template.svg"] {
        std::fs::copy(src.join(f), dst.join(f)).unwrap();
    }
    dst
}

fn with_skin(ron: &str, colour: &str) -> String {
    let skin = ron.find("skin:").expect("palette skin");
    let hash = skin + ron[skin..].find('#').unwrap();
    format!("{}{colour}{}", &ron[..hash], &ron[hash + 7..])
}

fn wait_for<T>(what: &str, log: &dyn Fn() -> String, f: &mut dyn FnMut() -> Option<T>) -> T {
    let t0 = Instant::now();
    loop {
        if let Some(v) = f() {
            return v;
        }
        assert!(
            t0.elapsed() < Duration::from_secs(60),
            "timed out waiting for {what}; log:\n{}",
            log()
        );
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// A plain HTTP GET (panics on no answer): (status line, headers, body).
fn get(addr: &str, path: &str) -> (String, String, Vec<u8>) {
    try_get(addr, path).unwrap_or_else(|| panic!("no HTTP answer from {addr}{path}"))
}

/// A plain HTTP/1.1 GET: (status line, headers, body), `None` without an answer. Reads up to `Content-Length` (or to
/// the end of the stream when there is none).
fn try_get(addr: &str, path: &str) -> Option<(String, String, Vec<u8>)> {
    let mut c = TcpStream::connect(addr).ok()?;
    c.set_read_timeout(Some(Duration::from_secs(10))).ok();
    write!(
        c,
        "GET {path} HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n\r\n"
    )
    .unwrap();
    let mut raw = Vec::new();
    let mut buf = [0u8; 65536];
    let mut want: Option<usize> = None;
    loop {
        if let Some(split) = raw.windows(4).position(|w| w == b"\r\n\r\n") {
            if want.is_none() {
                let head = String::from_utf8_lossy(&raw[..split]).to_ascii_lowercase();
                want = head
                    .lines()
                    .find_map(|l| l.strip_prefix("content-length:"))
                    .and_then(|v| v.trim().parse::<usize>().ok())
                    .map(|n| split + 4 + n);
            }
            if want.is_some_and(|n| raw.len() >= n) {
                break;
            }
        }
        match c.read(&mut buf) {
            Ok(0) | Err(_) => break,
            Ok(k) => raw.extend_from_slice(&buf[..k]),
        }
    }
    let split = raw.windows(4).position(|w| w == b"\r\n\r\n")?;
    let head = String::from_utf8_lossy(&raw[..split]).to_string();
    let status = head.lines().next().unwrap_or("").to_string();
    Some((status, head, raw[split + 4..].to_vec()))
}

fn chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("FACETOON_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    for dir in std::env::split_paths(&path) {
        for name in ["chromium", "chromium-browser", "google-chrome"] {
            let p = dir.join(name);
            if p.is_file() {
                return Some(p);
            }
        }
    }
    None
}

/// One DevTools connection to the page.
struct Page {
    ws: tungstenite::WebSocket<tungstenite::stream::MaybeTlsStream<TcpStream>>,
    id: u64,
}

impl Page {
    /// Evaluates a JavaScript expression in the page (awaiting promises) and returns its value.
    fn eval(&mut self, expr: &str) -> serde_json::Value {
        self.id += 1;
        let msg = serde_json::json!({
            "id": self.id,
            "method": "Runtime.evaluate",
            "params": {"expression": expr, "returnByValue": true, "awaitPromise": true},
        });
        self.ws
            .send(tungstenite::Message::text(msg.to_string()))
            .expect("DevTools send");
        loop {
            let m = self.ws.read().expect("DevTools read");
            let Ok(text) = m.to_text() else { continue };
            let v: serde_json::Value = serde_json::from_str(text).unwrap_or_default();
            if v["id"] == self.id {
                return v["result"]["result"]["value"].clone();
            }
        }
    }
}

/// What the page shows: the picture's frame number, a checksum of its pixels (read through a
/// canvas once it has loaded; null before), the banner's visibility and text.
const PROBE: &str = r#"(async () => {
  const img = document.getElementById('frame');
  const banner = document.getElementById('error');
  let sum = null;
  if (img && img.complete && img.naturalWidth > 0) {
    const c = document.createElement('canvas');
    c.width = img.naturalWidth; c.height = img.naturalHeight;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    sum = 0;
    for (let i = 0; i < d.length; i++) { sum = (sum * 31 + d[i]) % 1000000007; }
  }
  return {frame: img ? img.dataset.frame : null, src: img ? img.src : null, sum,
          banner: banner ? !banner.hidden : null, text: banner ? banner.textContent : null};
})()"#;

#[test]
fn preview_page_follows_edits_and_shows_errors_in_chromium() {
    let Some(browser) = chromium() else {
        assert!(
            std::env::var_os("CI").is_none(),
            "CI is set but Chromium is missing (`apt-get install -y chromium`)"
        );
        eprintln!(
            "SKIPPED preview browser test: no chromium on PATH (apt-get install -y chromium)"
        );
        return;
    };
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("templates");
    let t = copy_template("ava", &root);
    let file = t.join("template.ron");
    let ron = std::fs::read_to_string(&file).unwrap();
    let out_dir = tempfile::tempdir().unwrap();
    let out = out_dir.path().join("out.png");
    let log_path = out_dir.path().join("log");
    let log_file = std::fs::File::create(&log_path).unwrap();
    let _app = Kill(
        Command::new(env!("CARGO_BIN_EXE_facetoon"))
            .args(["render", "--watch", "--serve", "127.0.0.1:0"])
            .args(["--size", "128", "--style", "cartoon", "--template", "ava"])
            .args(["--templates", s(&root), "-o", s(&out)])
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(log_file)
            .spawn()
            .expect("facetoon starts"),
    );
    let logged = || std::fs::read_to_string(&log_path).unwrap_or_default();
    let addr = wait_for("the preview address", &logged, &mut || {
        let l = logged();
        if l.contains("cannot watch") {
            return Some(String::new());
        }
        let rest = l.split("preview on http://").nth(1)?;
        let addr = rest.split('/').next()?.to_string();
        l.contains("watching").then_some(addr)
    });
    if addr.is_empty() {
        eprintln!("SKIPPED: no file watching here ({})", logged().trim());
        return;
    }
    assert!(addr.starts_with("127.0.0.1:"), "{addr}");
    assert!(!logged().contains("warning"), "loopback needs no warning");
    // The endpoints: the picture as PNG (the file on disk) and SVG; the page.
    let (status, head, png) = get(&addr, "/frame.png");
    assert!(status.contains("200"), "{status}");
    assert!(head.to_ascii_lowercase().contains("image/png"), "{head}");
    assert_eq!(png, std::fs::read(&out).unwrap());
    let (_, head, svg) = get(&addr, "/frame.svg");
    assert!(
        head.to_ascii_lowercase().contains("image/svg+xml"),
        "{head}"
    );
    assert!(String::from_utf8_lossy(&svg).contains("<svg"));
    let (_, _, page) = get(&addr, "/");
    assert!(String::from_utf8_lossy(&page).contains("EventSource('/events')"));
    assert!(get(&addr, "/nothing").0.contains("404"));

    // The browser.
    let profile = tempfile::tempdir().unwrap();
    let mut chrome = Command::new(&browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--remote-debugging-port=0",
        ])
        .arg(format!("--user-data-dir={}", s(profile.path())))
        .arg(format!("http://{addr}/"))
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("chromium starts");
    let stderr = chrome.stderr.take().unwrap();
    let _chrome = Kill(chrome);
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(stderr)
            .lines()
            .map_while(Result::ok)
        {
            if let Some(ws) = line.split("DevTools listening on ").nth(1) {
                tx.send(ws.trim().to_string()).ok();
            }
        }
    });
    let browser_ws = rx
        .recv_timeout(Duration::from_secs(60))
        .expect("chromium prints its DevTools address");
    let devtools = browser_ws
        .trim_start_matches("ws://")
        .split('/')
        .next()
        .unwrap()
        .to_string();
    let page_ws = wait_for("the page target", &logged, &mut || {
        let (_, _, body) = try_get(&devtools, "/json/list")?;
        let v: serde_json::Value = serde_json::from_slice(&body).ok()?;
        v.as_array()?
            .iter()
            .find(|t| t["type"] == "page" && t["url"].as_str().is_some_and(|u| u.contains(&addr)))
            .and_then(|t| t["webSocketDebuggerUrl"].as_str().map(str::to_string))
    });
    let (ws, _) = tungstenite::connect(page_ws.as_str()).expect("DevTools websocket");
    let mut page = Page { ws, id: 0 };
    let mut probe = || page.eval(PROBE);
    let first = wait_for("the first picture in the page", &logged, &mut || {
        let v = probe();
        v["sum"].is_number().then_some(v)
    });
    assert_eq!(first["banner"], false, "{first}");

    // A template edit: the page's picture changes by itself.
    std::fs::write(&file, with_skin(&ron, "#30c030")).unwrap();
    let second = wait_for("the page's picture to change", &logged, &mut || {
        let v = probe();
        (v["sum"].is_number() && v["sum"] != first["sum"] && v["frame"] != first["frame"])
            .then_some(v)
    });
    assert_eq!(second["banner"], false, "{second}");

    // A broken save: the banner appears with the diagnostic; the picture stays.
    std::fs::write(&file, ron.replace("skin:", "skni:")).unwrap();
    let broken = wait_for("the error banner", &logged, &mut || {
        let v = probe();
        (v["banner"] == true).then_some(v)
    });
    let text = broken["text"].as_str().unwrap_or("");
    assert!(text.contains("skni"), "banner: {text}");
    assert!(
        text.contains("template.ron"),
        "the banner names the file: {text}"
    );
    assert_eq!(broken["sum"], second["sum"], "the last good picture stays");

    // Fixed: the banner goes, the new picture shows.
    std::fs::write(&file, with_skin(&ron, "#3030c0")).unwrap();
    wait_for("the banner to go", &logged, &mut || {
        let v = probe();
        (v["banner"] == false && v["sum"] != second["sum"]).then_some(v)
    });
}

/// Issue 8 item 5, as the page sees it: from a template save to the `event: frame` on
/// `/events` that makes the page reload its picture (one 512 px cartoon frame), ten saves.
/// A measured report (printed with `--nocapture`), not a timed assertion: every save must
/// produce exactly one new frame event, in order.
#[test]
fn save_to_page_event_latency_report() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("templates");
    let t = copy_template("ava", &root);
    let file = t.join("template.ron");
    let ron = std::fs::read_to_string(&file).unwrap();
    let out_dir = tempfile::tempdir().unwrap();
    let out = out_dir.path().join("out.png");
    let log_path = out_dir.path().join("log");
    let log_file = std::fs::File::create(&log_path).unwrap();
    let _app = Kill(
        Command::new(env!("CARGO_BIN_EXE_facetoon"))
            .args(["render", "--watch", "--serve", "127.0.0.1:0"])
            .args(["--size", "512", "--style", "cartoon", "--template", "ava"])
            .args(["--templates", s(&root), "-o", s(&out)])
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(log_file)
            .spawn()
            .expect("facetoon starts"),
    );
    let logged = || std::fs::read_to_string(&log_path).unwrap_or_default();
    let addr = wait_for("the preview address", &logged, &mut || {
        let l = logged();
        if l.contains("cannot watch") {
            return Some(String::new());
        }
        let rest = l.split("preview on http://").nth(1)?;
        let addr = rest.split('/').next()?.to_string();
        l.contains("watching").then_some(addr)
    });
    if addr.is_empty() {
        eprintln!("SKIPPED: no file watching here ({})", logged().trim());
        return;
    }
    // the page's event stream, each `event: frame` time-stamped as it arrives
    let mut c = TcpStream::connect(&addr).unwrap();
    write!(c, "GET /events HTTP/1.1\r\nHost: {addr}\r\n\r\n").unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(c).lines().map_while(Result::ok) {
            if line.trim() == "event: frame" && tx.send(Instant::now()).is_err() {
                break;
            }
        }
    });
    // the stream is open once the server has sent its first bytes; drain what came before
    std::thread::sleep(Duration::from_millis(500));
    while rx.try_recv().is_ok() {}
    let mut times = Vec::new();
    for i in 0..10 {
        let colour = format!("#{:02x}{:02x}{:02x}", 200 - i * 7, 150 + i * 5, 120);
        let saved = Instant::now();
        std::fs::write(&file, with_skin(&ron, &colour)).unwrap();
        let got = rx
            .recv_timeout(Duration::from_secs(30))
            .unwrap_or_else(|_| panic!("no frame event after save {i}; log:\n{}", logged()));
        times.push(got.duration_since(saved).as_secs_f64() * 1e3);
        // no second event for one save
        std::thread::sleep(Duration::from_millis(400));
        assert!(rx.try_recv().is_err(), "two frame events for save {i}");
    }
    let mut sorted = times.clone();
    sorted.sort_by(f64::total_cmp);
    println!(
        "template save → page's frame event: median {:.0} ms, max {:.0} ms (10 saves, 512 px cartoon)",
        sorted[5],
        sorted[9]
    );
}
