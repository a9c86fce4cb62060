//! Finds the TrueType font that the PNG writers embed (plotters' ab_glyph text needs
//! the font's bytes; embedding keeps the binary free of fontconfig and of run-time
//! font lookups). Default: DejaVu Sans from Debian's fonts-dejavu-core, which
//! scripts/setup.sh installs; `CASTFMU_FONT=/path/to/font.ttf` overrides.

use std::path::Path;

const DEFAULT_FONT: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

fn main() {
    println!("cargo::rerun-if-env-changed=CASTFMU_FONT");
    let font = std::env::var("CASTFMU_FONT").unwrap_or_else(|_| DEFAULT_FONT.to_string());
    if !Path::new(&font).is_file() {
        // A build script can only report by failing; this message is what the user sees.
        panic!(
            "castfmu embeds a TrueType font for the text in its PNG pictures, and `{font}` \
             does not exist. Install it with `scripts/setup.sh` (Debian package \
             fonts-dejavu-core) or point CASTFMU_FONT at any .ttf file."
        );
    }
    println!("cargo::rerun-if-changed={font}");
    println!("cargo::rustc-env=CASTFMU_FONT_PATH={font}");
}
