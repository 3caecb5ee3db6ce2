//! `fmi2GetEventIndicators` through the C API of every shipped FMU, sized by the
//! modelDescription's `numberOfEventIndicators` (3 for the controller, 0 for the others): the
//! declared size succeeds with finite values in every state the ME table allows; any other
//! size, and a NULL array of a non-zero size, is refused with fmi2Error and a logged message
//! naming the function and numberOfEventIndicators; a Co-Simulation instance refuses the call.

use std::ptr;

use seatvib_reliability::ffi::{ERROR, MODEL_EXCHANGE, OK};
use seatvib_reliability::fmu::Fmu;
use seatvib_reliability::logger;

fn fmus() -> Vec<Fmu> {
    Fmu::load_all().unwrap_or_else(|e| panic!("{e}"))
}

fn logged_error_naming(words: &[&str]) -> bool {
    logger::take()
        .iter()
        .any(|r| r.status >= ERROR && words.iter().all(|w| r.message.contains(w)))
}

#[test]
fn event_indicators_have_the_declared_size_and_refuse_others_with_a_message() {
    let _alone = seatvib_reliability::rss_exclusive();
    let mut with_indicators = 0;
    for fmu in fmus() {
        let api = &fmu.api;
        let nz = fmu.md.event_indicators;
        if fmu.id() == "PolePlacementController" {
            assert_eq!(nz, 3, "one indicator per actuator axis");
        }
        with_indicators += usize::from(nz > 0);
        let mut inst = fmu.instantiate_as(MODEL_EXCHANGE, "z", 4).unwrap();
        inst.initialize(0.0).unwrap(); // event mode
        let mut z = vec![f64::NAN; nz + 2];
        for mode in ["event", "continuous-time"] {
            logger::clear();
            // SAFETY: live component; z holds nz + 2 values.
            let status = unsafe { (api.get_event_indicators)(inst.c, z.as_mut_ptr(), nz) };
            assert_eq!(status, OK, "{}: nz = {nz} in {mode} mode", fmu.id());
            assert!(z[..nz].iter().all(|v| v.is_finite()), "{}: {z:?}", fmu.id());
            for wrong in [nz + 1, nz + 2, nz.wrapping_sub(1)] {
                if wrong > nz + 2 {
                    continue; // nz = 0: no smaller size
                }
                logger::clear();
                // SAFETY: as above, `wrong` <= nz + 2 values.
                let status = unsafe { (api.get_event_indicators)(inst.c, z.as_mut_ptr(), wrong) };
                assert_eq!(status, ERROR, "{}: ni = {wrong} (nz = {nz})", fmu.id());
                assert!(
                    logged_error_naming(&["fmi2GetEventIndicators", "numberOfEventIndicators"]),
                    "{}: no message for ni = {wrong}",
                    fmu.id()
                );
            }
            if nz > 0 {
                logger::clear();
                // SAFETY: a NULL array is checked before use.
                let status = unsafe { (api.get_event_indicators)(inst.c, ptr::null_mut(), nz) };
                assert_eq!(status, ERROR, "{}: NULL array", fmu.id());
                assert!(logged_error_naming(&["fmi2GetEventIndicators", "NULL"]));
            }
            if mode == "event" {
                // SAFETY: live component.
                assert_eq!(unsafe { (api.enter_continuous_time_mode)(inst.c) }, OK);
            }
        }
        let cs = fmu.instantiate("z_cs", 5).unwrap();
        logger::clear();
        // SAFETY: live component; z holds nz + 2 values.
        let status = unsafe { (api.get_event_indicators)(cs.c, z.as_mut_ptr(), nz) };
        assert_eq!(status, ERROR, "{}: CS instance", fmu.id());
        assert!(logged_error_naming(&[
            "fmi2GetEventIndicators",
            "not a function of CoSimulation"
        ]));
        logger::clear();
    }
    assert!(with_indicators >= 1, "no FMU with event indicators");
}
