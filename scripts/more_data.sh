        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
!        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
b        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
v        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
b        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
M        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
(        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
"        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
M        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
:        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
'        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
4        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
"        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
:        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
'        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
4        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
5        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
(        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
3        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
9        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
9        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
8        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
9        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
b        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
'        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
4        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
;        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
1        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
+        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
5        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
'        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
x        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
(        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
7        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
–        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
3        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
3        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
·        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
1        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
⁻        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
⁴        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
(        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
1        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
k        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
x        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
v        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
9        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
8        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
T        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
8        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
'        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
`        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
3        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
`        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
:        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
5        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
(        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
T        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
(        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
1        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
y        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
(        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
y        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
9        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
9        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
5        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
5        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
(        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
9        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
;        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
;        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
'        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
v        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
v        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
:        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
_        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
[        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
]        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
[        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
v        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
]        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
(        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
b        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
O        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
k        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
b        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
3        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
b        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
3        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
5        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
v        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
b        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
8        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
T        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
'        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
(        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
k        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
A        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
'        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
y        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
T        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
y        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
(        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
4        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
7        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
b        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
7        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
x        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
"        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
(        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
"        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
"        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
"        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
y        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
y        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
(        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
P        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
Y        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
_        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
y        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
(        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
C        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
N        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
R        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
R        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
T        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
_        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
P        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
Y        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
;        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
b        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
k        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
_        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
_        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
_        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
_        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
=        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
{        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
*        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
:        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
v        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
}        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
;        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
|        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
v        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
;        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
;        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
*        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
"        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
_        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
:        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
k        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
'        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
'        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
;        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
x        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
v        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
"        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
>        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
&        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
x        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
;        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
;        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
=        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
=        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
=        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
4        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
k        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
k        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
b        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
b        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
'        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
b        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
k        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
_        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
_        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
4        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
_        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
;        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
y        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
y        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
k        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
k        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
\        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
1        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
3        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
4        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
3        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
9        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
8        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
>        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
&        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
1        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
|        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
j        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
j        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
T        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
'        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
(        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
:        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
b        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
v        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
,        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
y        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
y        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
4        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
k        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
k        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
\        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
k        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
1        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
6        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
9        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
8        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
>        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
&        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
1        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
|        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
4        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
k        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
j        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
4        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
k        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
j        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
;        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
;        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
v        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
_        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
_        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
9        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
9        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
5        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
5        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
9        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
_        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
x        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
#        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
T        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
'        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
v        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
v        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
(        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
1        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
0        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
)        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
y        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
3        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
_        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
y        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
j        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
w        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
k        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
j        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
\        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
j        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
2        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
j        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
j        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
\        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
x        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
x        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
x        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
x        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
\        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
x        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
-        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
f        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
h        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
g        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
i        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
x        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
>        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
$        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
r        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
u        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
t        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
/        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
p        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
l        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
.        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
m        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
;        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
;        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
         # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
s        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
a        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
c        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
d        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
o        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
n        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
e        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;

        # The fifth model's gap pooled over its five held-out samples (1000 maps per set).
        pool_fifth "${fifth_samples[@]}" $results/gap.json > $results/pooled.md ;;
