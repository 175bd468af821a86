using UnityEngine;

// A script split into partial files: its own file carries its name, so Unity finds it.
public partial class Split : MonoBehaviour
{
}
