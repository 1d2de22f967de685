# Sourced by the tests that read VRML97 (face.wrl) and what tovrmlx3d
# converts it to: counts of points and faces, in awk.

# Numbers in the first "point [ ... ]" after a line matching $1, over $2.
count_points() {
	awk -v re="$1" -v dim="$2" '
	!done && $0 ~ re { c = 1 }
	c && !inp && /point[ \t]*\[/ { inp = 1; sub(/.*point[ \t]*\[/, "") }
	inp {
		line = $0
		if ((e = index(line, "]")) > 0) {
			line = substr(line, 1, e - 1); inp = 0; c = 0; done = 1
		}
		gsub(/,/, " ", line); n += split(line, a, " ")
	}
	END { print (n % dim == 0) ? n / dim : -1 }' "$3"
}

# Faces (-1 separators) in every "$1 [ ... ]"; -1 if one is no triangle.
count_faces() {
	awk -v field="$1" '
	$0 ~ "(^|[ \t])" field "[ \t]*\\[" { inx = 1; sub(/.*\[/, "") }
	inx {
		line = $0
		if ((e = index(line, "]")) > 0) {
			line = substr(line, 1, e - 1); inx = 0
		}
		gsub(/,/, " ", line); k = split(line, a, " ")
		for (i = 1; i <= k; i++)
			if (a[i] == "-1") { if (v != 3) bad = 1; f++; v = 0 }
			else v++
	}
	END { print bad ? -1 : f + 0 }' "$2"
}
