//! Colours sampled from real photos are plausible: a fair-skinned colour photo gives warm skin,
//! and a grey photo (IMM subjects 02–04 are R = G = B) gives grey colours.

use crate::common;

use facetoon_photo::palette::{self, srgb_to_lab};
use facetoon_photo::{image_io, GreyImage, Landmarker};

fn colours(test: &str, file: &str) -> Option<palette::PhotoColors> {
    let dir = common::shared_or_skip("imm_face_db", test)?;
    let model = common::model_or_skip(test)?;
    let lm = Landmarker::load(Some(&model)).unwrap();
    let rgb = image_io::load_rgb(&dir.join(file)).unwrap();
    let face = lm.largest_face(&GreyImage::from_rgb(&rgb)).unwrap();
    Some(palette::sample(&rgb, &face.points))
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn a_colour_photo_gives_warm_skin_and_darker_features() {
    let Some(c) = colours("a_colour_photo_gives_warm_skin", "01-1m.jpg") else {
        return;
    };
    println!("{c:?}");
    let skin = c.skin.expect("skin");
    assert!(skin[0] > skin[1] && skin[1] > skin[2], "skin {skin:?}");
    let lab = |v: Option<[u8; 3]>| srgb_to_lab(v.expect("sampled"));
    let (s, l, i) = (lab(c.skin), lab(c.lips), lab(c.iris));
    assert!(l[1] > s[1], "lips are redder than skin: {l:?} vs {s:?}");
    assert!(i[0] < s[0], "the iris is darker than the skin");
    assert!(
        lab(c.sclera)[0] > i[0],
        "eye whites are lighter than the iris"
    );
    assert!(c.hair.is_some());
    // white balance lifts the dim indoor light: the skin gets lighter, stays warm
    let wb = c.white_balanced([253, 252, 250]).skin.unwrap();
    assert!(srgb_to_lab(wb)[0] > s[0] && wb[0] > wb[2], "{wb:?}");
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn a_grey_photo_gives_grey_colours() {
    let Some(c) = colours("a_grey_photo_gives_grey_colours", "02-1m.jpg") else {
        return;
    };
    println!("{c:?}");
    for v in [c.skin, c.lips, c.iris, c.brow, c.sclera]
        .into_iter()
        .flatten()
    {
        let lab = srgb_to_lab(v);
        let chroma = (lab[1] * lab[1] + lab[2] * lab[2]).sqrt();
        assert!(chroma < 6.0, "{v:?} has chroma {chroma}");
    }
}
