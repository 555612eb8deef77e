use super::*;

#[test]
fn series_rows_and_components() {
    let mut s = Series::new(2);
    s.push(&[1.0, 2.0]);
    s.push(&[3.0]);
    assert_eq!(s.len(), 2);
    assert_eq!(s.row(0), &[1.0, 2.0]);
    assert!(s.row(1)[1].is_nan());
    assert_eq!(s.component(0).collect::<Vec<_>>(), vec![1.0, 3.0]);
    assert_eq!(s.last().unwrap()[0], 3.0);
    assert_eq!(Series::new(0).len(), 0);
}

#[test]
fn csv_has_one_column_per_component_and_parses_back() {
    let mut log = Log {
        q: Series::new(2),
        tau: Series::new(2),
        h_e: Series::new(6),
        ..Default::default()
    };
    for k in 0..3 {
        let t = k as f64 * 1e-3;
        log.t.push(t);
        log.q.push(&[t, -t]);
        log.tau.push(&[1.5]);
        log.h_e.push(&[0.0; 6]);
    }
    let csv = log.to_csv();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "t,q1,q2,tau1,tau2,h_e1,h_e2,h_e3,h_e4,h_e5,h_e6");
    assert_eq!(lines.len(), 4);
    for (k, line) in lines[1..].iter().enumerate() {
        let fields: Vec<&str> = line.split(',').collect();
        assert_eq!(fields.len(), 11);
        let t: f64 = fields[0].parse().unwrap();
        assert_eq!(t, k as f64 * 1e-3);
        assert_eq!(fields[2].parse::<f64>().unwrap(), -t);
        assert_eq!(fields[4], "", "a missing value is an empty field");
    }
    assert_eq!(log.index_at(0.0015), 2);
    assert_eq!(log.index_at(10.0), 2);
}

fn sample_row(k: usize) -> ([f64; 2], [f64; 6]) {
    let t = k as f64;
    ([t, -t], [t; 6])
}

/// Records samples 0..n (q = (k, −k), τ of width 1, h_e = k) into `r`.
fn feed(r: &mut impl Recorder, n: usize) {
    for k in 0..n {
        let (q, h) = sample_row(k);
        r.record(&Sample {
            t: k as f64,
            q: &q,
            qd: &q,
            tau: &q[..1],
            h_e: &h,
            q_d: (k % 2 == 0).then_some(&q[..]),
            ..Default::default()
        })
        .unwrap();
    }
}

#[test]
fn the_streamed_csv_is_the_in_memory_logs_csv() {
    let mut log = Log::default();
    let mut csv = CsvWriter::new(Vec::new());
    feed(&mut (&mut log, &mut csv), 7);
    assert_eq!(csv.rows(), 7);
    let streamed = String::from_utf8(csv.finish().unwrap()).unwrap();
    assert_eq!(streamed, log.to_csv());
    assert!(streamed.starts_with("t,q1,q2,qd1,qd2,q_d1,q_d2,tau1,h_e1"));
    // q_d is missing at odd samples: empty fields.
    assert!(
        streamed
            .lines()
            .nth(2)
            .unwrap()
            .starts_with("1,1,-1,1,-1,,,1,")
    );
}

#[test]
fn a_decimated_log_keeps_multiples_of_its_stride_and_the_last_sample() {
    for (capacity, n) in [(8, 5), (8, 8), (8, 9), (8, 100), (2, 33), (5, 1000)] {
        let mut d = Decimated::new(capacity);
        feed(&mut d, n);
        let stride = d.stride();
        assert_eq!(d.samples(), n);
        let log = d.finish();
        assert!(log.len() <= capacity + 1, "{capacity} {n}: {}", log.len());
        let kept: Vec<usize> = log.t.iter().map(|t| *t as usize).collect();
        let mut expected: Vec<usize> = (0..n).step_by(stride).collect();
        if *expected.last().unwrap() != n - 1 {
            expected.push(n - 1);
        }
        assert_eq!(kept, expected, "capacity {capacity}, {n} samples");
        // Rows stay whole: q = (k, −k) and h_e = k at the kept k.
        for (i, k) in kept.iter().enumerate() {
            assert_eq!(log.q.row(i), &sample_row(*k).0);
            assert_eq!(log.h_e.row(i), &sample_row(*k).1);
        }
        if n <= capacity {
            assert_eq!(stride, 1, "a run that fits is kept whole");
        } else {
            // The coarsest stride that fits: half of it would not.
            assert!(n.div_ceil(stride) <= capacity && n.div_ceil(stride / 2) > capacity);
        }
    }
}

#[test]
fn csv_fields_with_separators_quotes_or_formulas_are_escaped() {
    assert_eq!(csv_field("q1"), "q1");
    assert_eq!(csv_field("a,b"), "\"a,b\"");
    assert_eq!(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
    assert_eq!(csv_field("two\nlines"), "\"two\nlines\"");
    assert_eq!(csv_field(" padded"), "\" padded\"");
    assert_eq!(csv_field("=HYPERLINK(1)"), "'=HYPERLINK(1)");
    assert_eq!(csv_field("@SUM(A1),x"), "\"'@SUM(A1),x\"");
    // Every escaped field reads back as one field holding the text (a
    // minimal RFC 4180 reader: quoted field, "" is a quote).
    for s in ["a,b", "x\"y", "l1\r\nl2", "\",\"", "plain", "-1"] {
        let field = csv_field(s);
        let line = format!("{field},end");
        let (text, rest) = match line.strip_prefix('"') {
            None => {
                let (a, b) = line.split_once(',').unwrap();
                (a.to_string(), b)
            }
            Some(quoted) => {
                let mut text = String::new();
                let mut chars = quoted.char_indices().peekable();
                let mut end = quoted.len();
                while let Some((i, c)) = chars.next() {
                    if c == '"' {
                        if chars.peek().map(|(_, c)| *c) == Some('"') {
                            chars.next();
                            text.push('"');
                        } else {
                            end = i + 1;
                            break;
                        }
                    } else {
                        text.push(c);
                    }
                }
                (text, &quoted[end + 1..])
            }
        };
        assert_eq!(rest, "end", "{s:?} -> {field}");
        assert_eq!(text.trim_start_matches('\''), s, "{s:?} -> {field}");
    }
}
