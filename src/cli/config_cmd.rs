//! `nutate config default` and `nutate config check`.

use super::{Global, print_json};

/// Arguments of `nutate config`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(subcommand)]
    action: Action,
}

#[derive(clap::Subcommand, Debug)]
enum Action {
    /// Print the embedded default configuration (TOML; JSON with --json).
    Default,
    /// Validate a configuration (with --config) and name each problem.
    Check,
    /// Print the configured paper satellite (`[satellite]`, `[array]`) as a `[vehicle]`
    /// description of any topology (TOML; JSON with --json): the starting point for your own
    /// spacecraft.
    Vehicle,
}

/// Runs `nutate config`.
pub fn run(args: &Args, g: &Global) -> anyhow::Result<()> {
    match args.action {
        Action::Default => {
            let cfg = nutate::config::NutateConfig::default();
            if g.json {
                // The schema tag is accepted (and ignored) when the JSON is read back.
                print_json(&nutate::output::Tagged::new("config", &cfg))
            } else {
                print!("{}", cfg.to_toml()?);
                Ok(())
            }
        }
        Action::Vehicle => {
            let cfg = g.config()?;
            let sat = cfg.spacecraft().resolve()?;
            let vehicle = nutate_spacecraft::Vehicle::from_satellite(&sat)?;
            #[derive(serde::Serialize)]
            struct Section {
                vehicle: nutate_spacecraft::Vehicle,
            }
            let section = Section { vehicle };
            if g.json {
                print_json(&section)
            } else {
                print!("{}", toml::to_string(&section)?);
                Ok(())
            }
        }
        Action::Check => {
            let cfg = g.config_unchecked()?;
            let problems = cfg.problems();
            if g.json {
                print_json(&nutate::output::ConfigCheckOutput {
                    schema: nutate::output::schema("config-check"),
                    valid: problems.is_empty(),
                    problems: problems.clone(),
                })?;
            } else if problems.is_empty() {
                println!("configuration is valid");
            } else {
                for p in &problems {
                    println!("{p}");
                }
            }
            if problems.is_empty() {
                Ok(())
            } else {
                anyhow::bail!("{} problem(s) in the configuration", problems.len())
            }
        }
    }
}
