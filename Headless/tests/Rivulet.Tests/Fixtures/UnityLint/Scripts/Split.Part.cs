using UnityEngine;

// A part of Split in Split.Part.cs: allowed, the script asset is Split.cs.
public partial class Split : MonoBehaviour
{
    int part;
}
