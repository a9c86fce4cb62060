//! Fields for ParaView: one VTK XML UnstructuredGrid (`.vtu`) per output time, made of
//! quads with cell data, and a `.pvd` collection listing them with their times.
//!
//! Why `.vtu` and not `.vtr` (rectilinear): the design asks for .vtu; the Bifilm model's
//! particle and background discretisations are unstructured and will go through the
//! same reader path in ParaView; and a graded structured mesh maps to quads losslessly.
//! The price (explicit points and connectivity) is small next to the cell data.
//!
//! The writer is our own (a few dozen lines of XML) rather than vtkio: it needs only
//! this one cell type, and writes either ASCII with shortest round-trip decimals
//! (readable, diffable) or inline base64 binary (`format="binary"`, UInt64 size header,
//! little endian) — both bit-exact. `Float64` throughout.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use base64::Engine as _;

use super::field::{FieldError, StructuredField};

/// VTK cell type of a 4-node quadrilateral.
const VTK_QUAD: u8 = 9;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum VtkEncoding {
    /// Decimal text, shortest round-trip representation.
    Ascii,
    /// Inline base64 of little-endian binary, smaller than ASCII.
    #[default]
    Base64,
}

#[derive(Debug, thiserror::Error)]
pub enum VtkError {
    #[error("cannot write `{path}`")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("invalid field for `{path}`")]
    Field {
        path: PathBuf,
        #[source]
        source: FieldError,
    },
    #[error(
        "cell array name `{0}` cannot be written: use letters, digits, `_`, `.`, `-` or spaces"
    )]
    BadName(String),
    #[error("invalid piece for `{path}`: {what}")]
    Piece { path: PathBuf, what: String },
    #[error("time {time} of a series step is not finite or goes backwards (last was {last})")]
    BadTime { time: f64, last: f64 },
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> VtkError + '_ {
    move |source| VtkError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Writes `field` as a `.vtu` file at `path`: `nx·ny` quads on `(nx+1)(ny+1)` points
/// (z = 0), each cell array as `Float64` CellData.
pub fn write_vtu(
    path: &Path,
    field: &StructuredField,
    encoding: VtkEncoding,
) -> Result<(), VtkError> {
    field.validate().map_err(|source| VtkError::Field {
        path: path.to_path_buf(),
        source,
    })?;
    for (name, _) in field.cell_arrays {
        let ok = !name.is_empty()
            && name
                .chars()
                .all(|c| c.is_alphanumeric() || "_.- ".contains(c));
        if !ok {
            return Err(VtkError::BadName(name.to_string()));
        }
    }
    fs::write(path, vtu_string(field, encoding)).map_err(io_err(path))
}

/// The `.vtu` document for a validated field.
fn vtu_string(field: &StructuredField, encoding: VtkEncoding) -> String {
    let (nx, ny) = (field.nx(), field.ny());
    let npx = nx + 1;
    let mut points = Vec::with_capacity(3 * field.point_count());
    for &y in field.y_edges {
        for &x in field.x_edges {
            points.extend_from_slice(&[x, y, 0.0]);
        }
    }
    // Counter-clockwise quads: (i,j) (i+1,j) (i+1,j+1) (i,j+1), point index i + npx·j.
    let mut connectivity = Vec::with_capacity(4 * field.cell_count());
    for j in 0..ny {
        for i in 0..nx {
            let p = (i + npx * j) as i64;
            let n = npx as i64;
            connectivity.extend_from_slice(&[p, p + 1, p + 1 + n, p + n]);
        }
    }
    let offsets: Vec<i64> = (1..=field.cell_count() as i64).map(|c| 4 * c).collect();
    let types = vec![VTK_QUAD; field.cell_count()];

    let mut s = String::new();
    // Writing into a String cannot fail: the `let _ =` below discard an Ok(()).
    s.push_str("<?xml version=\"1.0\"?>\n");
    let header = match encoding {
        VtkEncoding::Ascii => "",
        VtkEncoding::Base64 => " header_type=\"UInt64\"",
    };
    let _ = writeln!(
        s,
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\"{header}>"
    );
    s.push_str("  <UnstructuredGrid>\n");
    let _ = writeln!(
        s,
        "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">",
        field.point_count(),
        field.cell_count()
    );
    s.push_str("      <CellData>\n");
    for (name, values) in field.cell_arrays {
        data_array(&mut s, encoding, name, 1, values);
    }
    s.push_str("      </CellData>\n      <Points>\n");
    data_array(&mut s, encoding, "Points", 3, &points);
    s.push_str("      </Points>\n      <Cells>\n");
    data_array(&mut s, encoding, "connectivity", 1, &connectivity);
    data_array(&mut s, encoding, "offsets", 1, &offsets);
    data_array(&mut s, encoding, "types", 1, &types);
    s.push_str("      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
    s
}

/// A scalar type a DataArray can hold.
trait VtkScalar: Copy {
    const TYPE: &'static str;
    fn ascii(self, out: &mut String);
    fn le_bytes(self, out: &mut Vec<u8>);
}

impl VtkScalar for f64 {
    const TYPE: &'static str = "Float64";
    fn ascii(self, out: &mut String) {
        // Shortest round-trip decimal; VTK's parser reads exponent form.
        let _ = write!(out, "{self:e}");
    }
    fn le_bytes(self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_le_bytes());
    }
}

impl VtkScalar for i64 {
    const TYPE: &'static str = "Int64";
    fn ascii(self, out: &mut String) {
        let _ = write!(out, "{self}");
    }
    fn le_bytes(self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_le_bytes());
    }
}

impl VtkScalar for u8 {
    const TYPE: &'static str = "UInt8";
    fn ascii(self, out: &mut String) {
        let _ = write!(out, "{self}");
    }
    fn le_bytes(self, out: &mut Vec<u8>) {
        out.push(self);
    }
}

fn data_array<T: VtkScalar>(
    s: &mut String,
    encoding: VtkEncoding,
    name: &str,
    components: usize,
    values: &[T],
) {
    let format = match encoding {
        VtkEncoding::Ascii => "ascii",
        VtkEncoding::Base64 => "binary",
    };
    let _ = writeln!(
        s,
        "        <DataArray type=\"{}\" Name=\"{name}\" NumberOfComponents=\"{components}\" format=\"{format}\">",
        T::TYPE
    );
    match encoding {
        VtkEncoding::Ascii => {
            // Six values a line keeps the file readable in an editor.
            for chunk in values.chunks(6) {
                s.push_str("          ");
                for (k, v) in chunk.iter().enumerate() {
                    if k > 0 {
                        s.push(' ');
                    }
                    v.ascii(s);
                }
                s.push('\n');
            }
        }
        VtkEncoding::Base64 => {
            // VTK's inline binary: base64 of (UInt64 byte count ++ data), one block.
            let mut bytes = Vec::with_capacity(8 + values.len() * 8);
            // In-memory size equals the little-endian encoding for f64, i64 and u8.
            let n = std::mem::size_of_val(values);
            bytes.extend_from_slice(&(n as u64).to_le_bytes());
            for v in values {
                v.le_bytes(&mut bytes);
            }
            s.push_str("          ");
            s.push_str(&base64::engine::general_purpose::STANDARD.encode(&bytes));
            s.push('\n');
        }
    }
    s.push_str("        </DataArray>\n");
}

/// VTK cell type of a single point (a particle).
const VTK_VERTEX: u8 = 1;

/// An unstructured piece with point and cell data: the bifilm's fluid mesh (quads,
/// nodal velocity as point data, element pressure as cell data) and its particles (a
/// point set, one vertex cell per particle).
#[derive(Debug, Clone, Default)]
pub struct UnstructuredPiece<'a> {
    /// Points (m), z = 0.
    pub points: Vec<[f64; 2]>,
    /// Point indices of every cell, concatenated.
    pub connectivity: Vec<i64>,
    /// End of each cell in `connectivity`.
    pub offsets: Vec<i64>,
    /// VTK cell type of each cell.
    pub types: Vec<u8>,
    /// `(name, components, values)`: `components` values per point (vectors get a zero
    /// z component appended when 2).
    pub point_data: Vec<(&'a str, usize, Vec<f64>)>,
    /// `(name, values)`: one value per cell.
    pub cell_data: Vec<(&'a str, Vec<f64>)>,
}

impl<'a> UnstructuredPiece<'a> {
    /// The quads of the tensor mesh `xs × ys` (nodes `i + nx' j`, elements `i + nx j`).
    pub fn quads(xs: &[f64], ys: &[f64]) -> Self {
        let npx = xs.len();
        let (nx, ny) = (npx.saturating_sub(1), ys.len().saturating_sub(1));
        let points = ys
            .iter()
            .flat_map(|&y| xs.iter().map(move |&x| [x, y]))
            .collect();
        let mut connectivity = Vec::with_capacity(4 * nx * ny);
        for j in 0..ny {
            for i in 0..nx {
                let p = (i + npx * j) as i64;
                let n = npx as i64;
                connectivity.extend_from_slice(&[p, p + 1, p + 1 + n, p + n]);
            }
        }
        Self {
            points,
            connectivity,
            offsets: (1..=(nx * ny) as i64).map(|c| 4 * c).collect(),
            types: vec![VTK_QUAD; nx * ny],
            ..Default::default()
        }
    }

    /// A point set: one vertex cell per point.
    pub fn point_set(points: &[[f64; 2]]) -> Self {
        let n = points.len() as i64;
        Self {
            points: points.to_vec(),
            connectivity: (0..n).collect(),
            offsets: (1..=n).collect(),
            types: vec![VTK_VERTEX; points.len()],
            ..Default::default()
        }
    }

    fn check(&self, path: &Path) -> Result<(), VtkError> {
        let bad = |what: String| VtkError::Piece {
            path: path.to_path_buf(),
            what,
        };
        let (np, nc) = (self.points.len(), self.types.len());
        if self.offsets.len() != nc
            || self.offsets.last().copied().unwrap_or(0) as usize != self.connectivity.len()
        {
            return Err(bad(format!(
                "{nc} cells but {} offsets ending at {:?} for {} connectivity entries",
                self.offsets.len(),
                self.offsets.last(),
                self.connectivity.len()
            )));
        }
        if let Some(p) = self
            .connectivity
            .iter()
            .find(|&&p| p < 0 || p as usize >= np)
        {
            return Err(bad(format!("point index {p} outside the {np} points")));
        }
        for (name, comps, values) in &self.point_data {
            check_name(name)?;
            if values.len() != comps * np {
                return Err(bad(format!(
                    "point array `{name}` has {} values for {np} points × {comps}",
                    values.len()
                )));
            }
        }
        for (name, values) in &self.cell_data {
            check_name(name)?;
            if values.len() != nc {
                return Err(bad(format!(
                    "cell array `{name}` has {} values for {nc} cells",
                    values.len()
                )));
            }
        }
        Ok(())
    }
}

fn check_name(name: &str) -> Result<(), VtkError> {
    let ok = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_alphanumeric() || "_.- ".contains(c));
    if ok {
        Ok(())
    } else {
        Err(VtkError::BadName(name.to_string()))
    }
}

/// Writes an [`UnstructuredPiece`] as a `.vtu` file.
pub fn write_piece(
    path: &Path,
    piece: &UnstructuredPiece,
    encoding: VtkEncoding,
) -> Result<(), VtkError> {
    piece.check(path)?;
    let mut s = String::new();
    s.push_str("<?xml version=\"1.0\"?>\n");
    let header = match encoding {
        VtkEncoding::Ascii => "",
        VtkEncoding::Base64 => " header_type=\"UInt64\"",
    };
    let _ = writeln!(
        s,
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\"{header}>"
    );
    s.push_str("  <UnstructuredGrid>\n");
    let _ = writeln!(
        s,
        "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">",
        piece.points.len(),
        piece.types.len()
    );
    s.push_str("      <PointData>\n");
    for (name, comps, values) in &piece.point_data {
        if *comps == 2 {
            // ParaView draws glyphs of 3-component vectors.
            let v3: Vec<f64> = values.chunks(2).flat_map(|c| [c[0], c[1], 0.0]).collect();
            data_array(&mut s, encoding, name, 3, &v3);
        } else {
            data_array(&mut s, encoding, name, *comps, values);
        }
    }
    s.push_str("      </PointData>\n      <CellData>\n");
    for (name, values) in &piece.cell_data {
        data_array(&mut s, encoding, name, 1, values);
    }
    s.push_str("      </CellData>\n      <Points>\n");
    let points: Vec<f64> = piece
        .points
        .iter()
        .flat_map(|p| [p[0], p[1], 0.0])
        .collect();
    data_array(&mut s, encoding, "Points", 3, &points);
    s.push_str("      </Points>\n      <Cells>\n");
    data_array(&mut s, encoding, "connectivity", 1, &piece.connectivity);
    data_array(&mut s, encoding, "offsets", 1, &piece.offsets);
    data_array(&mut s, encoding, "types", 1, &piece.types);
    s.push_str("      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
    fs::write(path, s).map_err(io_err(path))
}

/// A time series of `.vtu` files and the `.pvd` collection that lists them, rewritten
/// after every step so that an interrupted run still leaves a readable collection.
#[derive(Debug)]
pub struct FieldSeries {
    dir: PathBuf,
    stem: String,
    encoding: VtkEncoding,
    steps: Vec<(f64, String)>,
}

impl FieldSeries {
    /// A series writing `DIR/STEM_NNNN.vtu` and `DIR/STEM.pvd`; creates `dir`.
    pub fn create(dir: &Path, stem: &str, encoding: VtkEncoding) -> Result<Self, VtkError> {
        fs::create_dir_all(dir).map_err(io_err(dir))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            stem: stem.to_string(),
            encoding,
            steps: Vec::new(),
        })
    }

    /// Writes the field at `time` (s) and updates the collection; returns the .vtu path.
    pub fn write_step(&mut self, time: f64, field: &StructuredField) -> Result<PathBuf, VtkError> {
        let last = self.steps.last().map_or(f64::NEG_INFINITY, |s| s.0);
        if !time.is_finite() || time < last {
            return Err(VtkError::BadTime { time, last });
        }
        let file = format!("{}_{:04}.vtu", self.stem, self.steps.len());
        let path = self.dir.join(&file);
        write_vtu(&path, field, self.encoding)?;
        self.steps.push((time, file));
        self.write_pvd()?;
        Ok(path)
    }

    /// Writes an unstructured piece at `time` (s) and updates the collection.
    pub fn write_piece_step(
        &mut self,
        time: f64,
        piece: &UnstructuredPiece,
    ) -> Result<PathBuf, VtkError> {
        let last = self.steps.last().map_or(f64::NEG_INFINITY, |s| s.0);
        if !time.is_finite() || time < last {
            return Err(VtkError::BadTime { time, last });
        }
        let file = format!("{}_{:04}.vtu", self.stem, self.steps.len());
        let path = self.dir.join(&file);
        write_piece(&path, piece, self.encoding)?;
        self.steps.push((time, file));
        self.write_pvd()?;
        Ok(path)
    }

    /// Path of the `.pvd` collection (open this one in ParaView).
    pub fn pvd_path(&self) -> PathBuf {
        self.dir.join(format!("{}.pvd", self.stem))
    }

    /// Number of steps written so far.
    pub fn len(&self) -> usize {
        self.steps.len()
    }

    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }

    fn write_pvd(&self) -> Result<(), VtkError> {
        let mut s = String::from("<?xml version=\"1.0\"?>\n");
        s.push_str(
            "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n",
        );
        for (time, file) in &self.steps {
            let _ = writeln!(
                s,
                "    <DataSet timestep=\"{time:e}\" group=\"\" part=\"0\" file=\"{}\"/>",
                xml_attr(file)
            );
        }
        s.push_str("  </Collection>\n</VTKFile>\n");
        let path = self.pvd_path();
        // Write then rename: a reader never sees a half-written collection.
        let tmp = self.dir.join(format!(".{}.pvd.tmp", self.stem));
        fs::write(&tmp, s).map_err(io_err(&tmp))?;
        fs::rename(&tmp, &path).map_err(io_err(&path))
    }
}

/// Escapes the characters XML does not allow in a double-quoted attribute.
fn xml_attr(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn graded() -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
        let x = vec![0.0, 0.001, 0.003, 0.026];
        let y = vec![0.0, 0.1, 0.15, 0.2, 0.3];
        let cells = 3 * 4;
        let t: Vec<f64> = (0..cells).map(|k| 900.0 + k as f64 / 3.0).collect();
        let fl: Vec<f64> = (0..cells).map(|k| (k as f64 * 0.1).sin().abs()).collect();
        (x, y, t, fl)
    }

    fn decode<T: Copy>(
        node: roxmltree::Node,
        encoding: VtkEncoding,
        from: fn(&[u8]) -> T,
        parse: fn(&str) -> T,
    ) -> Vec<T> {
        let text = node.text().unwrap_or("").trim();
        match encoding {
            VtkEncoding::Ascii => text.split_whitespace().map(parse).collect(),
            VtkEncoding::Base64 => {
                let bytes = base64::engine::general_purpose::STANDARD
                    .decode(text)
                    .unwrap();
                let n = u64::from_le_bytes(bytes[..8].try_into().unwrap()) as usize;
                let data = &bytes[8..];
                assert_eq!(n, data.len(), "size header");
                let size = std::mem::size_of::<T>();
                data.chunks(size).map(from).collect()
            }
        }
    }

    fn f64_le(b: &[u8]) -> f64 {
        f64::from_le_bytes(b.try_into().unwrap())
    }
    fn i64_le(b: &[u8]) -> i64 {
        i64::from_le_bytes(b.try_into().unwrap())
    }

    fn check_vtu(encoding: VtkEncoding) {
        let (x, y, t, fl) = graded();
        let arrays: [(&str, &[f64]); 2] = [("T", &t), ("liquid_fraction", &fl)];
        let field = StructuredField {
            x_edges: &x,
            y_edges: &y,
            cell_arrays: &arrays,
        };
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("f.vtu");
        write_vtu(&path, &field, encoding).unwrap();
        let text = fs::read_to_string(&path).unwrap();
        let doc = roxmltree::Document::parse(&text).expect("well-formed XML");
        let root = doc.root_element();
        assert_eq!(root.attribute("type"), Some("UnstructuredGrid"));
        let piece = doc.descendants().find(|n| n.has_tag_name("Piece")).unwrap();
        assert_eq!(piece.attribute("NumberOfPoints"), Some("20"));
        assert_eq!(piece.attribute("NumberOfCells"), Some("12"));
        let array = |name: &str| {
            doc.descendants()
                .find(|n| n.has_tag_name("DataArray") && n.attribute("Name") == Some(name))
                .unwrap_or_else(|| panic!("DataArray {name}"))
        };
        let f = |s: &str| s.parse::<f64>().unwrap();
        let i = |s: &str| s.parse::<i64>().unwrap();
        let back_t = decode(array("T"), encoding, f64_le, f);
        assert_eq!(
            back_t.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            t.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
        );
        let back_fl = decode(array("liquid_fraction"), encoding, f64_le, f);
        assert_eq!(back_fl, fl);
        let points = decode(array("Points"), encoding, f64_le, f);
        assert_eq!(points.len(), 60);
        // Point of vertex (i=2, j=3) is (x[2], y[3], 0).
        let p = 2 + 4 * 3;
        assert_eq!(&points[3 * p..3 * p + 3], &[x[2], y[3], 0.0]);
        let conn = decode(array("connectivity"), encoding, i64_le, i);
        assert_eq!(conn.len(), 48);
        // Cell (i=1, j=2) = cell 7: corners (1,2) (2,2) (2,3) (1,3).
        assert_eq!(&conn[28..32], &[9, 10, 14, 13]);
        let offsets = decode(array("offsets"), encoding, i64_le, i);
        assert_eq!(offsets.last(), Some(&48));
        let types = decode(
            array("types"),
            encoding,
            |b| b[0],
            |s| s.parse::<u8>().unwrap(),
        );
        assert!(types.iter().all(|&c| c == VTK_QUAD) && types.len() == 12);
    }

    #[test]
    fn vtu_ascii_is_well_formed_and_exact() {
        check_vtu(VtkEncoding::Ascii);
    }

    #[test]
    fn vtu_base64_is_well_formed_and_exact() {
        check_vtu(VtkEncoding::Base64);
    }

    #[test]
    fn pvd_lists_every_step_with_its_time() {
        let (x, y, t, _) = graded();
        let arrays: [(&str, &[f64]); 1] = [("T", &t)];
        let field = StructuredField {
            x_edges: &x,
            y_edges: &y,
            cell_arrays: &arrays,
        };
        let dir = tempfile::tempdir().unwrap();
        let mut series =
            FieldSeries::create(&dir.path().join("vtk"), "casting", VtkEncoding::Base64).unwrap();
        let times = [0.0, 0.1 + 0.2, 12.5];
        for &time in &times {
            let p = series.write_step(time, &field).unwrap();
            assert!(p.is_file());
        }
        assert!(
            series.write_step(1.0, &field).is_err(),
            "time went backwards"
        );
        let text = fs::read_to_string(series.pvd_path()).unwrap();
        let doc = roxmltree::Document::parse(&text).unwrap();
        let sets: Vec<_> = doc
            .descendants()
            .filter(|n| n.has_tag_name("DataSet"))
            .collect();
        assert_eq!(sets.len(), 3);
        for (set, &time) in sets.iter().zip(&times) {
            let ts: f64 = set.attribute("timestep").unwrap().parse().unwrap();
            assert_eq!(ts.to_bits(), time.to_bits());
            assert!(dir
                .path()
                .join("vtk")
                .join(set.attribute("file").unwrap())
                .is_file());
        }
    }

    /// The bifilm's pieces: quads with nodal vectors and element scalars, and a point
    /// set; every value comes back bit for bit, 2-vectors padded with z = 0.
    #[test]
    fn unstructured_pieces_round_trip() {
        for encoding in [VtkEncoding::Ascii, VtkEncoding::Base64] {
            let xs = [0.0, 0.001, 0.003];
            let ys = [0.0, 0.002];
            let mut piece = UnstructuredPiece::quads(&xs, &ys);
            let v: Vec<f64> = (0..12).map(|k| 0.1 * k as f64 - 0.35).collect();
            piece.point_data.push(("velocity", 2, v.clone()));
            piece.cell_data.push(("pressure", vec![1.5, -2.25]));
            let dir = tempfile::tempdir().unwrap();
            let path = dir.path().join("fluid.vtu");
            write_piece(&path, &piece, encoding).unwrap();
            let text = fs::read_to_string(&path).unwrap();
            let doc = roxmltree::Document::parse(&text).expect("well-formed XML");
            let array = |name: &str| {
                doc.descendants()
                    .find(|n| n.has_tag_name("DataArray") && n.attribute("Name") == Some(name))
                    .unwrap_or_else(|| panic!("DataArray {name}"))
            };
            let f = |s: &str| s.parse::<f64>().unwrap();
            let i = |s: &str| s.parse::<i64>().unwrap();
            let vel = decode(array("velocity"), encoding, f64_le, f);
            assert_eq!(array("velocity").attribute("NumberOfComponents"), Some("3"));
            let expected: Vec<f64> = v.chunks(2).flat_map(|c| [c[0], c[1], 0.0]).collect();
            assert_eq!(vel, expected);
            assert_eq!(
                decode(array("pressure"), encoding, f64_le, f),
                vec![1.5, -2.25]
            );
            // element 1 = nodes (1, 2, 5, 4) counter-clockwise
            let conn = decode(array("connectivity"), encoding, i64_le, i);
            assert_eq!(&conn[4..8], &[1, 2, 5, 4]);

            let particles = [[0.001, 0.0005], [0.002, 0.0015]];
            let mut set = UnstructuredPiece::point_set(&particles);
            set.point_data.push(("area", 1, vec![1e-8, 2e-8]));
            let path = dir.path().join("particles.vtu");
            write_piece(&path, &set, encoding).unwrap();
            let text = fs::read_to_string(&path).unwrap();
            let doc = roxmltree::Document::parse(&text).unwrap();
            let piece_node = doc.descendants().find(|n| n.has_tag_name("Piece")).unwrap();
            assert_eq!(piece_node.attribute("NumberOfCells"), Some("2"));
            // a wrong-length array is refused with its name
            set.point_data.push(("bad", 1, vec![1.0]));
            let err = write_piece(&path, &set, encoding).unwrap_err();
            assert!(err.to_string().contains("particles.vtu"), "{err}");
        }
    }

    #[test]
    fn bad_field_names_the_file() {
        let x = [0.0, 1.0];
        let y = [0.0, 1.0];
        let t = [1.0, 2.0];
        let arrays: [(&str, &[f64]); 1] = [("T", &t)];
        let field = StructuredField {
            x_edges: &x,
            y_edges: &y,
            cell_arrays: &arrays,
        };
        let err =
            write_vtu(Path::new("/nonexistent/x.vtu"), &field, VtkEncoding::Ascii).unwrap_err();
        assert!(err.to_string().contains("x.vtu"), "{err}");
    }
}
