//! The writer against a small model of its own: a parameter of each type, an enumeration, a
//! structured name, an input, outputs with and without direct feedthrough, a calculated
//! parameter.

use std::str::FromStr;

use fmi_schema::fmi2::{Fmi2ModelDescription, ScalarVariableElement};
use seatvib_fmi::{
    describe, Causality, DefaultExperiment, Description, EnumType, Initial, Model, ModelInfo,
    TableBuilder, VarType, Variability, Variable,
};
use seatvib_model_description::{check, documentation, package, render, COMMITTED_DATE};

const MODE: EnumType = EnumType {
    name: "ToyMode",
    items: &[
        ("off", "Output held at zero"),
        ("on", "Output = gain * u"),
        ("boost", "Output = 2 * gain * u"),
    ],
};

#[derive(Clone)]
struct Toy {
    z: f64,
}

#[derive(Clone)]
struct ToyVars {
    gain: usize,
    u: usize,
    y: usize,
    z: usize,
    count: usize,
    gain2: usize,
}

impl Model for Toy {
    type Vars = ToyVars;

    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Toy",
        description: "A toy model <with> \"markup\" & quotes",
        version: "1.2.3",
        author: "tests",
        license: "MIT",
        copyright: "",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 2.0,
            step_size: 1e-3,
        },
        enum_types: &[&MODE],
    };

    fn declare(t: &mut TableBuilder) -> ToyVars {
        let gain = t.add(
            Variable::parameter("gain", 2.0, Some("N/m"), "Gain").with_range(Some(0.0), Some(1e6)),
        );
        t.add(
            Variable::parameter("mode", 2.0, None, "Mode")
                .with_type(VarType::Enumeration(&MODE))
                .with_variability(Variability::Tunable),
        );
        t.add(Variable::parameter("enabled", 1.0, None, "Enabled").with_type(VarType::Boolean));
        t.add(
            Variable::parameter("K[1,2]", -0.5, None, "A matrix entry")
                .with_variability(Variability::Tunable),
        );
        let u = t.add(Variable::input("u", 0.01, Some("m"), "Input").with_display_unit("mm"));
        let y =
            t.add(Variable::output("y", Some("N"), "Feedthrough output").with_dependencies(&[u]));
        let z = t.add(Variable::output("z", Some("m"), "Integral of u").with_display_unit("mm"));
        let count =
            t.add(Variable::output("count", None, "Steps taken").with_type(VarType::Integer));
        let gain2 = t.add(Variable::calculated_parameter(
            "gain_x2",
            Some("N/m"),
            "2 * gain",
        ));
        t.add(Variable::input("flag", 0.0, None, "A Boolean input").with_type(VarType::Boolean));
        ToyVars {
            gain,
            u,
            y,
            z,
            count,
            gain2,
        }
    }

    fn initialize(v: &ToyVars, values: &mut [f64]) -> Result<Self, String> {
        values[v.gain2] = 2.0 * values[v.gain];
        let mut toy = Toy { z: 0.0 };
        toy.calculate_outputs(v, values, 0.0);
        Ok(toy)
    }

    fn calculate_outputs(&mut self, v: &ToyVars, values: &mut [f64], _t: f64) {
        values[v.y] = values[v.gain] * values[v.u];
        values[v.z] = self.z;
    }

    fn do_step(&mut self, v: &ToyVars, values: &mut [f64], _t: f64, h: f64) -> Result<(), String> {
        self.z += values[v.u] * h;
        values[v.count] += 1.0;
        self.calculate_outputs(v, values, 0.0);
        Ok(())
    }

    fn save_state(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.z.to_le_bytes());
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let b: [u8; 8] = bytes
            .try_into()
            .map_err(|_| "expected 8 bytes".to_string())?;
        self.z = f64::from_le_bytes(b);
        Ok(())
    }
}

fn toy() -> Description {
    describe::<Toy>()
}

fn xml() -> String {
    render(&toy(), COMMITTED_DATE).expect("toy renders")
}

/// Rebuilds the GUID after a test edited the table (so only the intended rule fails).
fn regen(mut d: Description) -> Description {
    d.guid = seatvib_fmi::vars::guid(d.info.model_identifier, d.info.version, &d.variables);
    d
}

fn edited(f: impl FnOnce(&mut Description)) -> Description {
    let mut d = toy();
    f(&mut d);
    regen(d)
}

fn line_of(xml: &str, needle: &str) -> usize {
    xml.find(needle)
        .unwrap_or_else(|| panic!("{needle:?} not in XML:\n{xml}"))
}

#[test]
fn toy_is_valid() {
    check(&toy()).unwrap();
}

#[test]
fn root_and_capabilities() {
    let x = xml();
    assert!(x.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription fmiVersion=\"2.0\" modelName=\"Toy\""));
    for attr in [
        &format!("guid=\"{}\"", toy().guid) as &str,
        "description=\"A toy model &lt;with&gt; &quot;markup&quot; &amp; quotes\"",
        "author=\"tests\"",
        "version=\"1.2.3\"",
        "license=\"MIT\"",
        &format!("generationTool=\"seatvib {}\"", env!("CARGO_PKG_VERSION")),
        "generationDateAndTime=\"2026-01-01T00:00:00Z\"",
        "variableNamingConvention=\"structured\"",
        "numberOfEventIndicators=\"0\"",
        "<CoSimulation modelIdentifier=\"Toy\" canHandleVariableCommunicationStepSize=\"true\" \
         canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" \
         canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" \
         canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" \
         providesDirectionalDerivative=\"false\"/>",
        "<DefaultExperiment startTime=\"0.0\" stopTime=\"2.0\" stepSize=\"0.001\"/>",
    ] {
        assert!(x.contains(attr), "{attr} missing");
    }
    // Empty copyright is left out rather than written empty.
    assert!(!x.contains("copyright="));
    assert!(!x.contains("ModelExchange"));
    assert!(!x.contains("Derivatives"));
}

#[test]
fn element_order_is_the_schemas() {
    let x = xml();
    let order = [
        "<CoSimulation",
        "<UnitDefinitions>",
        "<TypeDefinitions>",
        "<LogCategories>",
        "<DefaultExperiment",
        "<ModelVariables>",
        "<ModelStructure>",
        "<Outputs>",
        "<InitialUnknowns>",
    ];
    let pos: Vec<usize> = order.iter().map(|e| line_of(&x, e)).collect();
    assert!(pos.windows(2).all(|w| w[0] < w[1]), "{pos:?}");
}

#[test]
fn units_only_the_used_ones() {
    let x = xml();
    assert!(x.contains("<Unit name=\"m\">\n      <BaseUnit m=\"1\"/>\n      <DisplayUnit name=\"mm\" factor=\"1000.0\"/>\n    </Unit>"));
    assert!(x.contains("<Unit name=\"N/m\">\n      <BaseUnit kg=\"1\" s=\"-2\"/>"));
    assert!(x.contains("<Unit name=\"N\">"));
    assert_eq!(x.matches("<Unit ").count(), 3, "{x}");
}

#[test]
fn enumeration_type_and_variable() {
    let x = xml();
    assert!(x.contains(
        "<SimpleType name=\"ToyMode\">\n      <Enumeration>\n        \
         <Item name=\"off\" value=\"1\" description=\"Output held at zero\"/>"
    ));
    assert!(x.contains("<Item name=\"boost\" value=\"3\""));
    assert!(x.contains(
        "<ScalarVariable name=\"mode\" valueReference=\"1\" description=\"Mode\" \
         causality=\"parameter\" variability=\"tunable\" initial=\"exact\">\n      \
         <Enumeration declaredType=\"ToyMode\" start=\"2\"/>"
    ));
}

#[test]
fn variables() {
    let x = xml();
    for s in [
        "<ScalarVariable name=\"gain\" valueReference=\"0\" description=\"Gain\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\">\n      <Real unit=\"N/m\" min=\"0.0\" max=\"1000000.0\" start=\"2.0\"/>",
        "<ScalarVariable name=\"enabled\" valueReference=\"2\" description=\"Enabled\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\">\n      <Boolean start=\"true\"/>",
        "<ScalarVariable name=\"K[1,2]\" valueReference=\"3\"",
        "<Real start=\"-0.5\"/>",
        // Inputs: start value, no initial.
        "<ScalarVariable name=\"u\" valueReference=\"4\" description=\"Input\" causality=\"input\" variability=\"continuous\">\n      <Real unit=\"m\" displayUnit=\"mm\" min=\"-1000.0\" max=\"1000.0\" start=\"0.01\"/>",
        // Calculated: no start.
        "<ScalarVariable name=\"y\" valueReference=\"5\" description=\"Feedthrough output\" causality=\"output\" variability=\"continuous\" initial=\"calculated\">\n      <Real unit=\"N\"/>",
        "<ScalarVariable name=\"count\" valueReference=\"7\" description=\"Steps taken\" causality=\"output\" variability=\"discrete\" initial=\"calculated\">\n      <Integer/>",
        "<ScalarVariable name=\"gain_x2\" valueReference=\"8\" description=\"2 * gain\" causality=\"calculatedParameter\" variability=\"fixed\" initial=\"calculated\">\n      <Real unit=\"N/m\"/>",
        "<ScalarVariable name=\"flag\" valueReference=\"9\" description=\"A Boolean input\" causality=\"input\" variability=\"discrete\">\n      <Boolean start=\"false\"/>",
    ] {
        assert!(x.contains(s), "missing:\n{s}\nin\n{x}");
    }
}

#[test]
fn model_structure() {
    let x = xml();
    assert!(x.contains(
        "    <Outputs>\n      <Unknown index=\"6\" dependencies=\"5\" dependenciesKind=\"dependent\"/>\n      \
         <Unknown index=\"7\" dependencies=\"\"/>\n      <Unknown index=\"8\" dependencies=\"\"/>\n    </Outputs>"
    ), "{x}");
    // Initial unknowns: the calculated outputs and the calculated parameter, by index; the knowns
    // they depend on are the parameters (1-4) plus their direct-feedthrough inputs.
    assert!(x.contains(
        "    <InitialUnknowns>\n      \
         <Unknown index=\"6\" dependencies=\"1 2 3 4 5\" dependenciesKind=\"dependent dependent dependent dependent dependent\"/>\n      \
         <Unknown index=\"7\" dependencies=\"1 2 3 4\" dependenciesKind=\"dependent dependent dependent dependent\"/>\n      \
         <Unknown index=\"8\" dependencies=\"1 2 3 4\" dependenciesKind=\"dependent dependent dependent dependent\"/>\n      \
         <Unknown index=\"9\" dependencies=\"1 2 3 4\" dependenciesKind=\"dependent dependent dependent dependent\"/>\n    \
         </InitialUnknowns>"
    ), "{x}");
}

#[test]
fn importer_parses_it() {
    let x = xml();
    let md = Fmi2ModelDescription::from_str(&x).expect("rust-fmi parses the XML");
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.guid, toy().guid);
    let cs = md.co_simulation.as_ref().expect("CoSimulation");
    assert_eq!(cs.model_identifier, "Toy");
    let vars = &md.model_variables.variables;
    assert_eq!(vars.len(), toy().variables.len());
    for (vr, (sv, v)) in vars.iter().zip(&toy().variables).enumerate() {
        assert_eq!(sv.name, v.name);
        assert_eq!(sv.value_reference as usize, vr);
    }
    match &vars[4].elem {
        ScalarVariableElement::Real(r) => assert_eq!(r.start, Some(0.01)),
        other => panic!("u is {other:?}"),
    }
    let outs = &md.model_structure.outputs.unknowns;
    assert_eq!(outs.iter().map(|u| u.index).collect::<Vec<_>>(), [6, 7, 8]);
    assert_eq!(outs[0].dependencies, [5]);
    assert!(outs[1].dependencies.is_empty());
    assert_eq!(md.model_structure.initial_unknowns.unknowns.len(), 4);
    assert!(md.model_structure.derivatives.unknowns.is_empty());
}

#[test]
fn rejects_bad_tables() {
    let cases: Vec<(&str, Description)> = vec![
        (
            "name already used",
            edited(|d| d.variables[1].name = "gain".into()),
        ),
        (
            "not a structured FMI name",
            edited(|d| d.variables[3].name = "K[1, 2]".into()),
        ),
        (
            "causality input with variability fixed is not allowed",
            edited(|d| d.variables[4].variability = Variability::Fixed),
        ),
        (
            "initial calculated is not allowed with causality parameter",
            edited(|d| d.variables[0].initial = Some(Initial::Calculated)),
        ),
        (
            "an input must not declare `initial`",
            edited(|d| d.variables[4].initial = Some(Initial::Exact)),
        ),
        (
            "only Real variables may be continuous",
            edited(|d| {
                d.variables[9].variability = Variability::Continuous;
            }),
        ),
        (
            "start value NaN is not finite",
            edited(|d| d.variables[0].start = f64::NAN),
        ),
        (
            "outside [0, 1000000]",
            edited(|d| d.variables[0].start = -1.0),
        ),
        (
            "min 2 is larger than max 1",
            edited(|d| {
                d.variables[0].min = Some(2.0);
                d.variables[0].max = Some(1.0);
            }),
        ),
        (
            "max is NaN",
            edited(|d| d.variables[0].max = Some(f64::NAN)),
        ),
        (
            "unit \"furlong\" is not defined",
            edited(|d| d.variables[0].unit = Some("furlong")),
        ),
        (
            "display unit \"deg\" is not a display unit of \"m\"",
            edited(|d| d.variables[4].display_unit = Some("deg")),
        ),
        (
            "display unit \"mm\" without a unit",
            edited(|d| {
                d.variables[3].display_unit = Some("mm");
            }),
        ),
        (
            "which is not an input",
            edited(|d| d.variables[5].depends_on = vec![0]),
        ),
        (
            "which does not exist",
            edited(|d| d.variables[5].depends_on = vec![99]),
        ),
        (
            "only outputs and calculated parameters declare dependencies",
            edited(|d| d.variables[0].depends_on = vec![4]),
        ),
        (
            "Boolean start value 0.5 is not 0 or 1",
            edited(|d| d.variables[2].start = 0.5),
        ),
        (
            "is not an item of \"ToyMode\"",
            edited(|d| d.variables[1].start = 4.0),
        ),
        (
            "only Real variables have a unit",
            edited(|d| d.variables[7].unit = Some("m")),
        ),
        (
            "modelIdentifier \"not-an-id\" is not a C identifier",
            edited(|d| d.info.model_identifier = "not-an-id"),
        ),
        (
            "stepSize 0 is not positive",
            edited(|d| d.info.default_experiment.step_size = 0.0),
        ),
        ("does not match the variable table", {
            let mut d = toy();
            d.guid = "{00000000-0000-0000-0000-000000000000}".into();
            d
        }),
    ];
    for (want, d) in cases {
        let err = check(&d).expect_err(want);
        assert!(err.contains(want), "expected {want:?} in:\n{err}");
        assert!(
            render(&d, COMMITTED_DATE).is_err(),
            "render accepted: {want}"
        );
    }
}

#[test]
fn infinite_bounds_mean_unbounded() {
    let d = edited(|d| {
        d.variables[0].min = Some(f64::NEG_INFINITY);
        d.variables[0].max = Some(f64::INFINITY);
    });
    let x = render(&d, COMMITTED_DATE).unwrap();
    assert!(x.contains("<Real unit=\"N/m\" start=\"2.0\"/>"), "{x}");
    assert!(!x.contains("inf") && !x.contains("NaN"));
}

#[test]
fn calculated_start_is_not_written() {
    // A start value on a calculated variable is ignored, whatever it is.
    let d = edited(|d| d.variables[5].start = f64::NAN);
    let x = render(&d, COMMITTED_DATE).unwrap();
    assert!(x.contains("initial=\"calculated\">\n      <Real unit=\"N\"/>"));
}

#[test]
fn rejects_bad_date() {
    assert!(render(&toy(), "2026-01-01 00:00:00").is_err());
}

#[test]
fn no_outputs_no_outputs_element() {
    let d = edited(|d| {
        for v in &mut d.variables {
            if matches!(
                v.causality,
                Causality::Output | Causality::CalculatedParameter
            ) {
                v.causality = Causality::Local;
                v.depends_on.clear();
            }
        }
    });
    let x = render(&d, COMMITTED_DATE).unwrap();
    assert!(x.contains("<ModelStructure/>"), "{x}");
    assert!(!x.contains("<Outputs") && !x.contains("<InitialUnknowns"));
}

#[test]
fn documentation_page() {
    let d = toy();
    let html = documentation(&d, "<h2>Provenance</h2><p>made up</p>");
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(html.contains(&d.guid));
    assert!(html.contains("A toy model &lt;with&gt; &quot;markup&quot; &amp; quotes"));
    assert!(html.contains("<h2>Provenance</h2><p>made up</p>"));
    assert!(html.contains("<h2>Reference run</h2>"));
    assert!(html.contains("<img src=\"reference_run.png\" alt=\"Toy: reference run"));
    for v in &d.variables {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{}",
            v.name
        );
    }
    assert!(
        html.contains("2 (on)"),
        "enumeration start shown with its item"
    );
    assert!(html.contains("<td>mm</td>"));
    assert!(html.contains("Enumeration <code>ToyMode</code>"));
    assert!(!html.contains("<script"), "self-contained, no scripts");
}

#[test]
fn packages_a_zip() {
    use std::io::Read;
    let dir = std::env::temp_dir().join(format!("seatvib-md-toy-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // A minimal 64-bit little-endian ELF header of a shared object (e_type = 3).
    let mut elf = vec![0u8; 64];
    elf[..7].copy_from_slice(b"\x7fELF\x02\x01\x01");
    elf[16] = 3;
    let lib = dir.join("libtoy.so");
    std::fs::write(&lib, &elf).unwrap();

    let out = dir.join("out");
    let t = 1_767_225_600; // 2026-01-01T00:00:00Z
    let fmu = package::write_fmu(&toy(), "<p>extra</p>", &lib, &out, t).unwrap();
    assert_eq!(fmu, out.join("Toy.fmu"));

    let mut zip = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
    let mut names: Vec<String> = zip.file_names().map(String::from).collect();
    names.sort();
    assert_eq!(
        names,
        [
            "binaries/linux64/Toy.so",
            "documentation/index.html",
            "modelDescription.xml"
        ]
    );
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut xml)
        .unwrap();
    assert_eq!(xml, render(&toy(), COMMITTED_DATE).unwrap());
    let mut so = Vec::new();
    let entry = zip.by_name("binaries/linux64/Toy.so").unwrap();
    assert_eq!(entry.compression(), zip::CompressionMethod::Deflated);
    assert_eq!(entry.unix_mode().map(|m| m & 0o777), Some(0o755));
    drop(entry);
    zip.by_name("binaries/linux64/Toy.so")
        .unwrap()
        .read_to_end(&mut so)
        .unwrap();
    assert_eq!(so, elf);

    // Not a shared library: refused with a message, no archive left behind.
    std::fs::write(&lib, b"not a library").unwrap();
    let err = package::write_fmu(&toy(), "", &lib, &dir.join("bad"), t).unwrap_err();
    assert!(err.contains("not an ELF shared library"), "{err}");
    assert!(!dir.join("bad").join("Toy.fmu").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}
