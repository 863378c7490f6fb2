#!/bin/sh
# scripts/table6.lua: Table 6 and the roll/pitch reductions, the paper's
# figures beside kinestat's (man/guide/optimisation.md).
. tests/lib.sh
expect_exit 0 $KS -s scripts/table6.lua
expect_out_match '^  front N1 \(mm\) +\(1490, 625\.36, 205\) +\(1490\.00, 625\.37, 205\.00\)$'
expect_out_match '^  front N3 \(mm\) +\(1509\.42, 570, 822\) +\(1509\.42, 570\.00, 822\.00\)$'
expect_out_match '^  rear N1 \(mm\) +\(-1406\.2, 678\.7, 211\) +\(-1406\.20, 678\.68, 211\.00\)$'
expect_out_match '^  rear N3 \(mm\) +\(-1605\.1, 615, 933\) +\(-1605\.02, 615\.00, 933\.00\)$'
expect_out_match '^  front K after \(N/mm\) +29\.19 +29\.192$'
expect_out_match '^  rear K after \(N/mm\) +32\.87 +32\.866$'
expect_out_match '^  front gain +\+31\.55 % +\+31\.57 % \(from K to 2 decimals: \+31\.55 %\)$'
expect_out_match '^  rear gain +\+54\.97 % +\+54\.95 % \(from K to 2 decimals: \+54\.97 %\)$'
expect_out_match '^  roll with the optimum \(deg\) +4\.35 +4\.363$'
expect_out_match '^  pitch with the optimum \(deg\) +1\.21 +-1\.212$'
expect_out_match '^  roll reduction +23\.28 % +23\.37 %$'
expect_out_match '^  pitch reduction +28\.40 % +29\.11 %$'
expect_out_match '^  CG with the optimum \(mm\) +\(18\.62, 67\.59, 867\.78\) +\(-18\.98, -68\.47, 867\.60\)$'
expect_out_match '^  roll before -> after \(deg\) +3\.053 -> 2\.133 \(-30\.13 %\)$'
# from another folder, and with the vehicle named
d=$(pwd)
(cd /tmp && "$KSABS" -s "$d/scripts/table6.lua") | grep -q '4\.363$' || fail "table6.lua from another folder"
expect_exit 0 $KS -s scripts/table6.lua vehicles/zhou2020.lua
expect_out_match '^  roll with the optimum \(deg\) +4\.35 +4\.363$'
finish
