# scripts/table4.lua: the paper's Table 4 beside kinestat's live answers
. tests/lib.sh
expect_exit 0 $KS -s scripts/table4.lua
expect_out_match '^paper, Adams/View \(Table 4\) +25\.32 +85\.37 +861\.11 +5\.51 +1\.64'
expect_out_match '^paper, proposed method \(Table 4\) +26\.09 +87\.88 +859\.87 +5\.67 +1\.69'
expect_out_match '^kinestat, four springs +0\.08 +-47\.93 +900\.08 +3\.053 +0\.005'
expect_out_match '^kinestat, four springs, model linkage +0\.31 +-43\.89 +899\.53 +2\.795 +0\.020'
expect_out_match '^kinestat, RR spring carrying no load +-26\.72 +-89\.29 +859\.52 +5\.694 +-1\.710'
finish
