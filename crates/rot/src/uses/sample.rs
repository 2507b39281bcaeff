//! `rot sample`: sets of rotations (uniform random, super-Fibonacci, Hopf grid).

use super::common::{OutputArgs, Writer};
use crate::records::fail;
use clap::{Args, ValueEnum};
use rand::SeedableRng;
use rand::distr::Distribution;
use rotkit::UnitQuaternion;
use rotkit::uses::sample::{UniformRotation, hopf_grid, super_fibonacci};

use std::io::{self, Write};
use std::process::ExitCode;

/// Sampling method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SampleMethod {
    /// Uniform random rotations (Haar measure, Shoemake 1992), reproducible with --seed.
    Random,
    /// Super-Fibonacci spiral (Alexa 2022): deterministic, low discrepancy, any count.
    SuperFibonacci,
    /// Hopf-fibration grid (Yershova et al. 2010): 72 * 8^level rotations; give --level.
    Hopf,
}

#[derive(Args)]
pub struct SampleArgs {
    /// How many rotations (random and super-fibonacci).
    #[arg(long)]
    count: Option<usize>,
    /// Sampling method.
    #[arg(long, value_enum, default_value_t = SampleMethod::SuperFibonacci)]
    method: SampleMethod,
    /// Resolution level of the Hopf grid (0 to 6: 72 to 18.9 million rotations).
    #[arg(long)]
    level: Option<u32>,
    /// Seed of the random generator (random only).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    #[command(flatten)]
    output: OutputArgs,
}

/// `rot sample`.
pub fn sample(a: SampleArgs) -> io::Result<ExitCode> {
    // Sets are built in memory (32 bytes a rotation): refuse sizes that cannot fit.
    const MAX_COUNT: usize = 50_000_000;
    if let Some(n) = a.count.filter(|&n| n > MAX_COUNT) {
        return Ok(fail(format!(
            "--count {n} is too large (at most {MAX_COUNT})"
        )));
    }
    let set: Vec<UnitQuaternion> = match (a.method, a.count, a.level) {
        (SampleMethod::Hopf, None, Some(level)) => match hopf_grid(level) {
            Ok(s) => s,
            Err(e) => return Ok(fail(e)),
        },
        (SampleMethod::Hopf, _, None) => {
            return Ok(fail("--method hopf needs --level L (72 * 8^L rotations)"));
        }
        (SampleMethod::Hopf, Some(_), Some(_)) => {
            return Ok(fail(
                "--method hopf takes --level, not --count (the grid size is 72 * 8^level)",
            ));
        }
        (_, None, _) => return Ok(fail("give the number of rotations with --count N")),
        (_, Some(_), Some(_)) => return Ok(fail("--level is only for --method hopf")),
        (SampleMethod::SuperFibonacci, Some(n), None) => super_fibonacci(n),
        (SampleMethod::Random, Some(n), None) => {
            let mut rng = rand::rngs::StdRng::seed_from_u64(a.seed);
            (0..n).map(|_| UniformRotation.sample(&mut rng)).collect()
        }
    };
    let mut w = match Writer::new(&a.output, Vec::new(), Vec::new()) {
        Ok(w) => w,
        Err(e) => return Ok(fail(e)),
    };
    for q in set {
        w.row(&[], q, &[])?;
    }
    w.out.flush()?;
    Ok(ExitCode::SUCCESS)
}
