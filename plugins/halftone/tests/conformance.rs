//! The halftone style against the SDK's conformance kit (statically linked here; facetoon
//! itself only ever loads it as a library).

#[test]
fn conforms_to_the_style_contract() {
    facetoon_sdk::conformance::check_all(&facetoon_halftone::Halftone);
}

#[test]
fn options_are_validated() {
    use facetoon_halftone::Options;
    assert!(Options::parse("").is_ok());
    assert!(Options::parse("dot_spacing: 0.1, ink: \"#000000\"").is_ok());
    for bad in ["(dot_spacing: 0.0)", "(tint: 2.0)", "(dots: 1)"] {
        assert!(Options::parse(bad).is_err(), "{bad}");
    }
}
