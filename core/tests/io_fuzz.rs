//! Fuzz-ish property tests: random bytes and mangled valid files never panic the parsers, and
//! `natural_cmp` is a total order.

use std::path::Path;

use facetoon_core::io::{self, asf, dlib, json, pts};
use proptest::prelude::*;

const VALID_PTS: &str = "version: 1\nn_points: 2\n{\n1.5 2\n3 4\n}\n";
const VALID_ASF: &str = "# c\n2\n0 4 0.1 0.2 0 0 1\n0 4 0.3 0.4 1 0 1\nx.jpg\n";
const VALID_XML: &str = "<dataset><images><image file='a.jpg'><box top='1' left='2' width='3' height='4'><part name='00' x='1' y='2'/><part name='01' x='3' y='4'/></box></image></images></dataset>";
const VALID_JSON: &str = "{\"scheme\": \"ibug68\", \"points\": [[1, 2], [3, 4]]}";

fn parse_all(text: &str) {
    let f = Path::new("fuzz");
    let _ = pts::parse_pts(text, f);
    let _ = asf::parse_asf(text, f);
    let _ = dlib::parse_dlib_xml(text, f);
    let _ = json::parse_json(text, f);
}

/// `text` with the byte range `[at, at + len)` replaced by `with` (on char boundaries).
fn mangle(text: &str, at: usize, len: usize, with: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let at = at % (chars.len() + 1);
    let end = (at + len).min(chars.len());
    chars[..at]
        .iter()
        .chain(with.chars().collect::<Vec<_>>().iter())
        .chain(&chars[end..])
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..300)) {
        parse_all(&dlib::decode_text(&bytes));
    }

    #[test]
    fn mangled_valid_files_never_panic(at in 0usize..200, len in 0usize..8, with in "[ -~\n\t{}<>'\"#:.0-9eE-]{0,6}") {
        for valid in [VALID_PTS, VALID_ASF, VALID_XML, VALID_JSON] {
            parse_all(&mangle(valid, at, len, &with));
        }
    }

    #[test]
    fn natural_cmp_is_a_total_order(a in "[a0-9]{0,5}", b in "[a0-9]{0,5}", c in "[a0-9]{0,5}") {
        use std::cmp::Ordering::*;
        let (ab, ba) = (io::natural_cmp(&a, &b), io::natural_cmp(&b, &a));
        prop_assert_eq!(ab, ba.reverse());
        prop_assert_eq!(ab == Equal, a == b);
        if ab != Greater && io::natural_cmp(&b, &c) != Greater {
            prop_assert_ne!(io::natural_cmp(&a, &c), Greater);
        }
    }
}

#[test]
fn valid_fuzz_seeds_parse() {
    // The seeds above must be valid, or the mangling test explores nothing useful.
    let f = Path::new("seed");
    assert_eq!(pts::parse_pts(VALID_PTS, f).unwrap().len(), 2);
    assert_eq!(asf::parse_asf(VALID_ASF, f).unwrap().relative.len(), 2);
    assert_eq!(
        dlib::parse_dlib_xml(VALID_XML, f).unwrap()[0].shape.len(),
        2
    );
    assert!(json::parse_json(VALID_JSON, f).is_ok());
}
