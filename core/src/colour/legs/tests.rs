use super::*;

#[test]
fn substitutes_numbers_with_negatives_in_parentheses() {
    assert_eq!(strip("({max} + {min})/2"), "(max + min)/2");
    assert_eq!(
        substitute("({max} + {min})/2", &[("max", 0.8), ("min", -0.25)]),
        "(0.8 + (-0.25))/2"
    );
    assert_eq!(
        substitute("{m21}·{R}", &[("m21", 0.17697), ("R", 0.123_456)]),
        "0.17697·0.1235"
    );
    assert_eq!(substitute("{x}", &[("x", 0.004_919_3)]), "0.004919");
    assert_eq!(substitute("{x}", &[("x", 0.012_345_6)]), "0.01235");
    assert_eq!(substitute("{x}", &[("x", -0.5)]), "(-0.5)");
    let v = formula(Some("V"), "{max}", &[("max", 0.8)], 0.8);
    assert_eq!(v.render(DECIMALS), "V = max = 0.8");
    let l = formula(
        Some("L"),
        "({max} + {min})/2",
        &[("max", 0.8), ("min", 0.2)],
        0.5,
    );
    assert_eq!(
        l.render(DECIMALS),
        "L = (max + min)/2 = (0.8 + 0.2)/2 = 0.5"
    );
    assert_eq!(l.render(1), "L = (max + min)/2 = (0.8 + 0.2)/2 = 0.5");
    assert_eq!(
        formula(None, "{x}/3", &[("x", 1.0)], 1.0 / 3.0).render(2),
        "1/3"
    );
}
