//! Measurement files: CSV (one observation a line) or JSON (an array of [`Observation`]).
//!
//! CSV header `time_s,link,station,satellite,range_<u>,sigma_<u>` with `<u>` = `m` (SI) or
//! `er` (the paper's Earth radii); `link` is `crosslink` or `ground`; `station` is the station
//! index and `satellite` `tracker|target` for ground links (empty otherwise). Lines starting
//! with `#` are comments. JSON is always SI.

use crate::OrbitError;
use crate::config::Units;
use crate::measurement::{Link, Observation, Satellite};
use std::fmt::Write as _;

/// Writes observations as CSV in `units`.
#[must_use]
pub fn to_csv(obs: &[Observation], units: Units) -> String {
    let u = match units {
        Units::Si => "m",
        Units::Paper => "er",
    };
    let mut s = format!(
        "# nutate od measurements (one-way range, time tag = reception)\ntime_s,link,station,satellite,range_{u},sigma_{u}\n"
    );
    for o in obs {
        let (link, st, sat) = match o.link {
            Link::Crosslink => ("crosslink", String::new(), ""),
            Link::Ground { station, satellite } => (
                "ground",
                station.to_string(),
                match satellite {
                    Satellite::Tracker => "tracker",
                    Satellite::Target => "target",
                },
            ),
        };
        let _ = writeln!(
            s,
            "{},{link},{st},{sat},{:.17e},{:.17e}",
            o.t,
            units.from_m(o.range),
            units.from_m(o.sigma)
        );
    }
    s
}

/// Writes observations as JSON (SI).
///
/// # Errors
/// [`OrbitError::Parse`] if serialisation fails.
pub fn to_json(obs: &[Observation]) -> Result<String, OrbitError> {
    serde_json::to_string_pretty(obs).map_err(|e| OrbitError::Parse {
        line: 0,
        reason: e.to_string(),
    })
}

/// Parses a CSV or JSON measurement file (JSON when the first non-blank character is `[`).
///
/// # Errors
/// [`OrbitError::Parse`] naming the line; [`OrbitError::NoMeasurements`] for an empty file.
pub fn parse(text: &str) -> Result<Vec<Observation>, OrbitError> {
    let obs = if text.trim_start().starts_with('[') {
        serde_json::from_str::<Vec<Observation>>(text).map_err(|e| OrbitError::Parse {
            line: e.line(),
            reason: e.to_string(),
        })?
    } else {
        parse_csv(text)?
    };
    if obs.is_empty() {
        return Err(OrbitError::NoMeasurements {
            reason: "the measurement file has no observation".into(),
        });
    }
    Ok(obs)
}

fn parse_csv(text: &str) -> Result<Vec<Observation>, OrbitError> {
    let mut units = None;
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        let ln = i + 1;
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        let err = |reason: String| OrbitError::Parse { line: ln, reason };
        if units.is_none() {
            units = Some(match (f.get(4).copied(), f.get(5).copied()) {
                (Some("range_m"), Some("sigma_m")) => Units::Si,
                (Some("range_er"), Some("sigma_er")) => Units::Paper,
                _ => {
                    return Err(err(format!(
                        "header must be time_s,link,station,satellite,range_m|er,sigma_m|er, got `{line}`"
                    )));
                }
            });
            continue;
        }
        if f.len() != 6 {
            return Err(err(format!("expected 6 fields, got {}", f.len())));
        }
        let num = |s: &str, what: &str| {
            s.parse::<f64>()
                .map_err(|_| err(format!("{what} `{s}` is not a number")))
        };
        let u = units.unwrap_or_default();
        let link = match f[1] {
            "crosslink" => Link::Crosslink,
            "ground" => Link::Ground {
                station: f[2]
                    .parse()
                    .map_err(|_| err(format!("station `{}` is not an index", f[2])))?,
                satellite: match f[3] {
                    "tracker" => Satellite::Tracker,
                    "target" => Satellite::Target,
                    other => {
                        return Err(err(format!("satellite `{other}` must be tracker|target")));
                    }
                },
            },
            other => return Err(err(format!("link `{other}` must be crosslink|ground"))),
        };
        out.push(Observation {
            t: num(f[0], "time")?,
            link,
            range: u.to_m(num(f[4], "range")?),
            sigma: u.to_m(num(f[5], "sigma")?),
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_round_trips_in_both_units() {
        let obs = vec![
            Observation {
                t: 0.0,
                link: Link::Crosslink,
                range: 3.5e7,
                sigma: 10.0,
            },
            Observation {
                t: 60.0,
                link: Link::Ground {
                    station: 1,
                    satellite: Satellite::Target,
                },
                range: 5.0e6,
                sigma: 2.0,
            },
        ];
        for u in [Units::Si, Units::Paper] {
            let back = parse(&to_csv(&obs, u)).unwrap();
            assert_eq!(back.len(), 2);
            assert_eq!(back[1].link, obs[1].link);
            // 17 significant digits survive; the ER conversion costs at most 1 ulp each way.
            assert!((back[0].range - obs[0].range).abs() < 1e-8);
        }
        let back = parse(&to_json(&obs).unwrap()).unwrap();
        assert_eq!(back, obs);
    }

    #[test]
    fn bad_files_are_typed_errors() {
        assert!(matches!(
            parse("time_s,link\n"),
            Err(OrbitError::Parse { line: 1, .. })
        ));
        let h = "time_s,link,station,satellite,range_m,sigma_m\n";
        assert!(matches!(parse(h), Err(OrbitError::NoMeasurements { .. })));
        assert!(matches!(
            parse(&format!("{h}0,crosslink,,,abc,10\n")),
            Err(OrbitError::Parse { line: 2, .. })
        ));
        assert!(matches!(
            parse(&format!("{h}0,laser,,,1,10\n")),
            Err(OrbitError::Parse { .. })
        ));
    }
}
